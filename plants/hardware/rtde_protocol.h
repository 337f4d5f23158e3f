#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

/// The UR Real-Time Data Exchange wire format (public RTDE guide, protocol version 2), shared by
/// the client and by the loopback server peer of the tests. Everything is big-endian; a package
/// is `uint16 size (header included) | uint8 type | payload`.
namespace tracepick::hardware {

/// Every RTDE protocol or transport failure: the message says what was expected and what came.
class RtdeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Package types (ASCII codes of the guide).
namespace rtde_type {
inline constexpr std::uint8_t kRequestProtocolVersion = 'V';
inline constexpr std::uint8_t kGetUrControlVersion = 'v';
inline constexpr std::uint8_t kTextMessage = 'M';
inline constexpr std::uint8_t kDataPackage = 'U';
inline constexpr std::uint8_t kSetupOutputs = 'O';
inline constexpr std::uint8_t kSetupInputs = 'I';
inline constexpr std::uint8_t kStart = 'S';
inline constexpr std::uint8_t kPause = 'P';
}  // namespace rtde_type
/// "'U' (85)" for messages.
std::string RtdeTypeLabel(std::uint8_t type);

inline constexpr std::size_t kRtdeHeaderSize = 3;

/// The field types of the guide, in the order of RtdeValue's alternatives.
enum class RtdeType { kBool, kUint8, kUint32, kUint64, kInt32, kDouble, kVector3d, kVector6d, kVector6Int32, kVector6Uint32 };
using RtdeValue = std::variant<bool, std::uint8_t, std::uint32_t, std::uint64_t, std::int32_t, double,
                               std::array<double, 3>, std::array<double, 6>, std::array<std::int32_t, 6>,
                               std::array<std::uint32_t, 6>>;

/// "BOOL", "UINT8", ..., "VECTOR6UINT32".
const char* RtdeTypeName(RtdeType type);
/// Parses a type name of a setup reply; throws RtdeError naming the text.
RtdeType ParseRtdeType(const std::string& name);
/// Bytes on the wire.
std::size_t RtdeTypeSize(RtdeType type);
RtdeType TypeOf(const RtdeValue& value);
/// A zero value of `type`.
RtdeValue ZeroValue(RtdeType type);

/// One configured recipe: the id the server gave and the names/types in order.
struct RtdeRecipe {
  std::uint8_t id{0};
  std::vector<std::string> names;
  std::vector<RtdeType> types;
  /// Index of `name`; throws RtdeError naming the recipe's fields when absent.
  int IndexOf(const std::string& name) const;
  std::size_t PayloadSize() const;  ///< data package payload bytes, recipe id included
};

/// Appends big-endian values.
class ByteWriter {
 public:
  void PutU8(std::uint8_t v) { bytes_.push_back(v); }
  void PutU16(std::uint16_t v);
  void PutU32(std::uint32_t v);
  void PutU64(std::uint64_t v);
  void PutI32(std::int32_t v) { PutU32(static_cast<std::uint32_t>(v)); }
  void PutDouble(double v);
  void PutString(const std::string& s) { bytes_.insert(bytes_.end(), s.begin(), s.end()); }
  void PutValue(const RtdeValue& value);
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads big-endian values from a payload; reading past its end throws RtdeError naming `what`
/// (the package being decoded) and the field.
class ByteReader {
 public:
  ByteReader(const std::vector<std::uint8_t>& bytes, std::string what) : bytes_(bytes), what_(std::move(what)) {}
  ByteReader(std::vector<std::uint8_t>&&, std::string) = delete;  // it keeps a reference
  std::uint8_t GetU8(const char* field);
  std::uint16_t GetU16(const char* field);
  std::uint32_t GetU32(const char* field);
  std::uint64_t GetU64(const char* field);
  std::int32_t GetI32(const char* field) { return static_cast<std::int32_t>(GetU32(field)); }
  double GetDouble(const char* field);
  std::string GetString(std::size_t n, const char* field);
  std::string GetRest() { return GetString(remaining(), "text"); }
  RtdeValue GetValue(RtdeType type, const std::string& field);
  std::size_t remaining() const { return bytes_.size() - pos_; }
  /// Throws RtdeError when bytes are left over (an oversized package).
  void ExpectEnd() const;

 private:
  void Need(std::size_t n, const char* field) const;
  const std::vector<std::uint8_t>& bytes_;
  std::string what_;
  std::size_t pos_ = 0;
};

/// A whole package.
struct RtdePacket {
  std::uint8_t type{0};
  std::vector<std::uint8_t> payload;
};
/// Header + payload; throws RtdeError when the payload does not fit the uint16 size field.
std::vector<std::uint8_t> EncodePacket(std::uint8_t type, const std::vector<std::uint8_t>& payload);

/// Cuts a byte stream into packages. A size field below the header size or above `max_size`
/// throws RtdeError (the stream cannot be resynchronised after that).
class RtdePacketFramer {
 public:
  explicit RtdePacketFramer(std::size_t max_size = 4096) : max_size_(max_size) {}
  void Append(const std::uint8_t* data, std::size_t n) { buffer_.insert(buffer_.end(), data, data + n); }
  std::optional<RtdePacket> Next();
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::size_t max_size_;
  std::vector<std::uint8_t> buffer_;
};

/// Splits "a,b,c" (the guide's variable lists); an empty text gives no names.
std::vector<std::string> SplitCommaList(const std::string& text);
std::string JoinCommaList(const std::vector<std::string>& names);

/// Data package payload: recipe id + values; checks the types against the recipe.
std::vector<std::uint8_t> EncodeDataPayload(const RtdeRecipe& recipe, const std::vector<RtdeValue>& values);
/// Decodes a data package payload of `recipe`; throws RtdeError for another recipe id, a short
/// payload (naming the field) or trailing bytes.
std::vector<RtdeValue> DecodeDataPayload(const RtdeRecipe& recipe, const std::vector<std::uint8_t>& payload);

/// Text message (protocol 2): uint8 length + message, uint8 length + source, uint8 level.
struct RtdeTextMessage {
  enum Level : std::uint8_t { kException = 0, kError = 1, kWarning = 2, kInfo = 3 };
  std::string message;
  std::string source;
  std::uint8_t level{kInfo};
  bool operator==(const RtdeTextMessage& o) const {
    return message == o.message && source == o.source && level == o.level;
  }
};
std::vector<std::uint8_t> EncodeTextMessage(const RtdeTextMessage& m);
RtdeTextMessage DecodeTextMessage(const std::vector<std::uint8_t>& payload);

}  // namespace tracepick::hardware
