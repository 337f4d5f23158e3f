#include "tracepick/plants/hardware/rtde_protocol.h"

#include <cstring>
#include <sstream>

namespace tracepick::hardware {

std::string RtdeTypeLabel(std::uint8_t type) {
  std::ostringstream s;
  if (type >= 32 && type < 127) s << '\'' << static_cast<char>(type) << "' ";
  s << '(' << static_cast<int>(type) << ')';
  return s.str();
}

namespace {
constexpr const char* kTypeNames[] = {"BOOL",     "UINT8",    "UINT32",   "UINT64",       "INT32",
                                      "DOUBLE",   "VECTOR3D", "VECTOR6D", "VECTOR6INT32", "VECTOR6UINT32"};
constexpr std::size_t kTypeSizes[] = {1, 1, 4, 8, 4, 8, 24, 48, 24, 24};
}  // namespace

const char* RtdeTypeName(RtdeType type) { return kTypeNames[static_cast<int>(type)]; }
std::size_t RtdeTypeSize(RtdeType type) { return kTypeSizes[static_cast<int>(type)]; }
RtdeType TypeOf(const RtdeValue& value) { return static_cast<RtdeType>(value.index()); }

RtdeType ParseRtdeType(const std::string& name) {
  for (int i = 0; i < 10; ++i)
    if (name == kTypeNames[i]) return static_cast<RtdeType>(i);
  // The server answers NOT_FOUND / IN_USE in place of a type for a bad variable.
  throw RtdeError("RTDE: unknown field type '" + name + "' in a setup reply");
}

RtdeValue ZeroValue(RtdeType type) {
  switch (type) {
    case RtdeType::kBool: return false;
    case RtdeType::kUint8: return std::uint8_t{0};
    case RtdeType::kUint32: return std::uint32_t{0};
    case RtdeType::kUint64: return std::uint64_t{0};
    case RtdeType::kInt32: return std::int32_t{0};
    case RtdeType::kDouble: return 0.0;
    case RtdeType::kVector3d: return std::array<double, 3>{};
    case RtdeType::kVector6d: return std::array<double, 6>{};
    case RtdeType::kVector6Int32: return std::array<std::int32_t, 6>{};
    case RtdeType::kVector6Uint32: return std::array<std::uint32_t, 6>{};
  }
  throw RtdeError("RTDE: bad type");
}

int RtdeRecipe::IndexOf(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  throw RtdeError("RTDE: recipe " + std::to_string(id) + " has no field '" + name + "' (fields: " +
                  JoinCommaList(names) + ")");
}

std::size_t RtdeRecipe::PayloadSize() const {
  std::size_t n = 1;
  for (RtdeType t : types) n += RtdeTypeSize(t);
  return n;
}

void ByteWriter::PutU16(std::uint16_t v) {
  PutU8(static_cast<std::uint8_t>(v >> 8));
  PutU8(static_cast<std::uint8_t>(v));
}
void ByteWriter::PutU32(std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) PutU8(static_cast<std::uint8_t>(v >> s));
}
void ByteWriter::PutU64(std::uint64_t v) {
  for (int s = 56; s >= 0; s -= 8) PutU8(static_cast<std::uint8_t>(v >> s));
}
void ByteWriter::PutDouble(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  PutU64(bits);
}

void ByteWriter::PutValue(const RtdeValue& value) {
  std::visit(
      [this](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) PutU8(v ? 1 : 0);
        else if constexpr (std::is_same_v<T, std::uint8_t>) PutU8(v);
        else if constexpr (std::is_same_v<T, std::uint32_t>) PutU32(v);
        else if constexpr (std::is_same_v<T, std::uint64_t>) PutU64(v);
        else if constexpr (std::is_same_v<T, std::int32_t>) PutI32(v);
        else if constexpr (std::is_same_v<T, double>) PutDouble(v);
        else if constexpr (std::is_same_v<T, std::array<double, 3>> || std::is_same_v<T, std::array<double, 6>>)
          for (double d : v) PutDouble(d);
        else if constexpr (std::is_same_v<T, std::array<std::int32_t, 6>>)
          for (std::int32_t d : v) PutI32(d);
        else
          for (std::uint32_t d : v) PutU32(d);
      },
      value);
}

void ByteReader::Need(std::size_t n, const char* field) const {
  if (remaining() < n)
    throw RtdeError("RTDE: truncated " + what_ + ": field '" + field + "' needs " + std::to_string(n) +
                    " bytes, " + std::to_string(remaining()) + " left");
}
std::uint8_t ByteReader::GetU8(const char* field) {
  Need(1, field);
  return bytes_[pos_++];
}
std::uint16_t ByteReader::GetU16(const char* field) {
  Need(2, field);
  std::uint16_t v = static_cast<std::uint16_t>((bytes_[pos_] << 8) | bytes_[pos_ + 1]);
  pos_ += 2;
  return v;
}
std::uint32_t ByteReader::GetU32(const char* field) {
  Need(4, field);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | bytes_[pos_++];
  return v;
}
std::uint64_t ByteReader::GetU64(const char* field) {
  Need(8, field);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | bytes_[pos_++];
  return v;
}
double ByteReader::GetDouble(const char* field) {
  std::uint64_t bits = GetU64(field);
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
std::string ByteReader::GetString(std::size_t n, const char* field) {
  Need(n, field);
  std::string s(bytes_.begin() + static_cast<std::ptrdiff_t>(pos_), bytes_.begin() + static_cast<std::ptrdiff_t>(pos_ + n));
  pos_ += n;
  return s;
}

RtdeValue ByteReader::GetValue(RtdeType type, const std::string& field) {
  const char* f = field.c_str();
  Need(RtdeTypeSize(type), f);
  switch (type) {
    case RtdeType::kBool: {
      std::uint8_t b = GetU8(f);
      if (b > 1) throw RtdeError("RTDE: " + what_ + ": BOOL field '" + field + "' has value " + std::to_string(b));
      return b == 1;
    }
    case RtdeType::kUint8: return GetU8(f);
    case RtdeType::kUint32: return GetU32(f);
    case RtdeType::kUint64: return GetU64(f);
    case RtdeType::kInt32: return GetI32(f);
    case RtdeType::kDouble: return GetDouble(f);
    case RtdeType::kVector3d: {
      std::array<double, 3> v;
      for (double& d : v) d = GetDouble(f);
      return v;
    }
    case RtdeType::kVector6d: {
      std::array<double, 6> v;
      for (double& d : v) d = GetDouble(f);
      return v;
    }
    case RtdeType::kVector6Int32: {
      std::array<std::int32_t, 6> v;
      for (auto& d : v) d = GetI32(f);
      return v;
    }
    case RtdeType::kVector6Uint32: {
      std::array<std::uint32_t, 6> v;
      for (auto& d : v) d = GetU32(f);
      return v;
    }
  }
  throw RtdeError("RTDE: bad type");
}

void ByteReader::ExpectEnd() const {
  if (remaining() != 0)
    throw RtdeError("RTDE: oversized " + what_ + ": " + std::to_string(remaining()) + " unexpected trailing bytes");
}

std::vector<std::uint8_t> EncodePacket(std::uint8_t type, const std::vector<std::uint8_t>& payload) {
  const std::size_t size = payload.size() + kRtdeHeaderSize;
  if (size > 0xFFFF)
    throw RtdeError("RTDE: package " + RtdeTypeLabel(type) + " of " + std::to_string(size) +
                    " bytes exceeds the uint16 size field");
  ByteWriter w;
  w.PutU16(static_cast<std::uint16_t>(size));
  w.PutU8(type);
  std::vector<std::uint8_t> out = w.bytes();
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

std::optional<RtdePacket> RtdePacketFramer::Next() {
  if (buffer_.size() < kRtdeHeaderSize) return std::nullopt;
  const std::size_t size = (static_cast<std::size_t>(buffer_[0]) << 8) | buffer_[1];
  if (size < kRtdeHeaderSize)
    throw RtdeError("RTDE: malformed package header: size field " + std::to_string(size) +
                    " is smaller than the 3-byte header (type " + RtdeTypeLabel(buffer_[2]) + ")");
  if (size > max_size_)
    throw RtdeError("RTDE: oversized package " + RtdeTypeLabel(buffer_[2]) + ": size field " + std::to_string(size) +
                    " exceeds the limit of " + std::to_string(max_size_) + " bytes");
  if (buffer_.size() < size) return std::nullopt;
  RtdePacket p;
  p.type = buffer_[2];
  p.payload.assign(buffer_.begin() + kRtdeHeaderSize, buffer_.begin() + static_cast<std::ptrdiff_t>(size));
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(size));
  return p;
}

std::vector<std::string> SplitCommaList(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string JoinCommaList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? "," : "") + names[i];
  return out;
}

std::vector<std::uint8_t> EncodeDataPayload(const RtdeRecipe& recipe, const std::vector<RtdeValue>& values) {
  if (values.size() != recipe.types.size())
    throw RtdeError("RTDE: recipe " + std::to_string(recipe.id) + " has " + std::to_string(recipe.types.size()) +
                    " fields, got " + std::to_string(values.size()) + " values");
  ByteWriter w;
  w.PutU8(recipe.id);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (TypeOf(values[i]) != recipe.types[i])
      throw RtdeError("RTDE: recipe " + std::to_string(recipe.id) + " field '" + recipe.names[i] + "' is " +
                      RtdeTypeName(recipe.types[i]) + ", got a " + RtdeTypeName(TypeOf(values[i])));
    w.PutValue(values[i]);
  }
  return w.bytes();
}

std::vector<RtdeValue> DecodeDataPayload(const RtdeRecipe& recipe, const std::vector<std::uint8_t>& payload) {
  ByteReader r(payload, "data package");
  const std::uint8_t id = r.GetU8("recipe_id");
  if (id != recipe.id)
    throw RtdeError("RTDE: data package for recipe " + std::to_string(id) + ", expected recipe " +
                    std::to_string(recipe.id));
  std::vector<RtdeValue> values;
  values.reserve(recipe.types.size());
  for (std::size_t i = 0; i < recipe.types.size(); ++i) values.push_back(r.GetValue(recipe.types[i], recipe.names[i]));
  r.ExpectEnd();
  return values;
}

std::vector<std::uint8_t> EncodeTextMessage(const RtdeTextMessage& m) {
  if (m.message.size() > 255 || m.source.size() > 255)
    throw RtdeError("RTDE: text message or source longer than 255 bytes");
  ByteWriter w;
  w.PutU8(static_cast<std::uint8_t>(m.message.size()));
  w.PutString(m.message);
  w.PutU8(static_cast<std::uint8_t>(m.source.size()));
  w.PutString(m.source);
  w.PutU8(m.level);
  return w.bytes();
}

RtdeTextMessage DecodeTextMessage(const std::vector<std::uint8_t>& payload) {
  ByteReader r(payload, "text message");
  RtdeTextMessage m;
  m.message = r.GetString(r.GetU8("message_length"), "message");
  m.source = r.GetString(r.GetU8("source_length"), "source");
  m.level = r.GetU8("warning_level");
  if (m.level > RtdeTextMessage::kInfo)
    throw RtdeError("RTDE: text message warning level " + std::to_string(m.level) + " is not 0-3");
  r.ExpectEnd();
  return m;
}

}  // namespace tracepick::hardware
