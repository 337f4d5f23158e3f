#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace tracepick {

/// 64-bit FNV-1a: a stable, platform-independent hash of bytes (seeds derived from names, data
/// fingerprints). Not cryptographic. Feed data in pieces by passing the previous result as `h`.
inline constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ull;

inline std::uint64_t Fnv1a64(const char* data, std::size_t size, std::uint64_t h = kFnv1aOffset) {
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

inline std::uint64_t Fnv1a64(std::string_view text, std::uint64_t h = kFnv1aOffset) {
  return Fnv1a64(text.data(), text.size(), h);
}

}  // namespace tracepick
