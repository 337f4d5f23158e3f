#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Geometry>

namespace tracepick::tracepen {

/// The live TracePen datagram (UDP, one pose per datagram), version 1. Fixed size 84 bytes, all
/// fields little-endian, IEEE-754 doubles:
///
///   offset size  field
///        0    4  magic       u32 0x4E455054 (the bytes 'T' 'P' 'E' 'N')
///        4    2  version     u16 = 1
///        6    2  length      u16 = 84 (the whole datagram)
///        8    4  sequence    u32, +1 per datagram (wraps; older or repeated ones are dropped)
///       12    4  flags       u32: bit 0 button pressed, bit 1 tracking valid; others must be 0
///       16    8  timestamp   f64, s, sender clock (informational)
///       24   24  position    3 x f64: pen tip x, y, z in the tracker frame P (m)
///       48   32  quaternion  4 x f64 in the order w, x, y, z: rotation of the tip frame T in P
///       80    4  crc32       u32, CRC-32 (IEEE 802.3, as zlib's crc32) of bytes 0..79
///
/// A receiver drops datagrams of any other size, magic, version or length, a bad CRC, reserved
/// flag bits, non-finite numbers, or a quaternion whose norm is not within 1e-3 of 1.
inline constexpr std::uint32_t kPenDatagramMagic = 0x4E455054u;
inline constexpr std::uint16_t kPenDatagramVersion = 1;
inline constexpr std::size_t kPenDatagramSize = 84;
inline constexpr std::uint32_t kPenFlagButton = 1u << 0;
inline constexpr std::uint32_t kPenFlagTracking = 1u << 1;

struct PenDatagram {
  std::uint32_t sequence{0};
  bool button{false};
  bool tracking{true};
  double timestamp{0.0};
  Eigen::Vector3d p_PT{Eigen::Vector3d::Zero()};
  Eigen::Quaterniond q_PT{Eigen::Quaterniond::Identity()};
};

using PenDatagramBytes = std::array<std::uint8_t, kPenDatagramSize>;

/// The bytes of a datagram (for senders and bridges).
PenDatagramBytes EncodePenDatagram(const PenDatagram& d);

/// Decodes and validates; on failure returns nullopt and, if `error` is given, why.
std::optional<PenDatagram> DecodePenDatagram(const std::uint8_t* data, std::size_t size, std::string* error = nullptr);

/// CRC-32 (IEEE, reflected polynomial 0xEDB88320, init and final xor 0xFFFFFFFF).
std::uint32_t Crc32(const std::uint8_t* data, std::size_t size);

}  // namespace tracepick::tracepen
