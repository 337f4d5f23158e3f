#include "tracepick/common/random_generator.h"

namespace tracepick {
namespace {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

std::uint64_t DeriveSeed(std::uint64_t base_seed, std::uint64_t index) {
  return SplitMix64(SplitMix64(base_seed) ^ SplitMix64(index + 0x632be59bd9b4e019ull));
}

}  // namespace tracepick
