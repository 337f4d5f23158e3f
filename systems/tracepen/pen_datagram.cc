#include "tracepick/systems/tracepen/pen_datagram.h"

#include <cmath>
#include <cstring>

namespace tracepick::tracepen {
namespace {

// Explicit byte order, so the format does not depend on the host.
void PutU32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void PutU16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void PutF64(std::uint8_t* p, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(bits >> (8 * i));
}
std::uint32_t GetU32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return v;
}
std::uint16_t GetU16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
double GetF64(const std::uint8_t* p) {
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  double v;
  std::memcpy(&v, &bits, 8);
  return v;
}

}  // namespace

std::uint32_t Crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

PenDatagramBytes EncodePenDatagram(const PenDatagram& d) {
  PenDatagramBytes b{};
  PutU32(&b[0], kPenDatagramMagic);
  PutU16(&b[4], kPenDatagramVersion);
  PutU16(&b[6], static_cast<std::uint16_t>(kPenDatagramSize));
  PutU32(&b[8], d.sequence);
  PutU32(&b[12], (d.button ? kPenFlagButton : 0u) | (d.tracking ? kPenFlagTracking : 0u));
  PutF64(&b[16], d.timestamp);
  for (int i = 0; i < 3; ++i) PutF64(&b[24 + 8 * i], d.p_PT[i]);
  PutF64(&b[48], d.q_PT.w());
  PutF64(&b[56], d.q_PT.x());
  PutF64(&b[64], d.q_PT.y());
  PutF64(&b[72], d.q_PT.z());
  PutU32(&b[80], Crc32(b.data(), 80));
  return b;
}

std::optional<PenDatagram> DecodePenDatagram(const std::uint8_t* data, std::size_t size, std::string* error) {
  const auto fail = [error](const std::string& why) -> std::optional<PenDatagram> {
    if (error) *error = why;
    return std::nullopt;
  };
  if (size != kPenDatagramSize) return fail("size " + std::to_string(size) + " != " + std::to_string(kPenDatagramSize));
  if (GetU32(data) != kPenDatagramMagic) return fail("bad magic");
  if (GetU16(data + 4) != kPenDatagramVersion) return fail("unsupported version " + std::to_string(GetU16(data + 4)));
  if (GetU16(data + 6) != kPenDatagramSize) return fail("length field " + std::to_string(GetU16(data + 6)));
  if (GetU32(data + 80) != Crc32(data, 80)) return fail("CRC mismatch");
  const std::uint32_t flags = GetU32(data + 12);
  if (flags & ~(kPenFlagButton | kPenFlagTracking)) return fail("reserved flag bits set");
  PenDatagram d;
  d.sequence = GetU32(data + 8);
  d.button = (flags & kPenFlagButton) != 0;
  d.tracking = (flags & kPenFlagTracking) != 0;
  d.timestamp = GetF64(data + 16);
  d.p_PT = Eigen::Vector3d(GetF64(data + 24), GetF64(data + 32), GetF64(data + 40));
  d.q_PT = Eigen::Quaterniond(GetF64(data + 48), GetF64(data + 56), GetF64(data + 64), GetF64(data + 72));
  if (!std::isfinite(d.timestamp) || !d.p_PT.allFinite() || !d.q_PT.coeffs().allFinite()) return fail("non-finite number");
  if (std::abs(d.q_PT.norm() - 1.0) > 1e-3) return fail("quaternion norm " + std::to_string(d.q_PT.norm()));
  d.q_PT.normalize();
  return d;
}

}  // namespace tracepick::tracepen
