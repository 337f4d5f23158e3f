#pragma once

#include <string>

namespace tracepick::perception {

/// The number format an FcnModel runs inference in. Weights are always kept, trained and saved
/// in float32; bfloat16 is an inference copy. On a CPU with AVX-512 BF16 (or AMX) oneDNN runs the
/// convolutions ~1.4x faster in bfloat16, and the quality maps move by ~1e-4 (0.6 % of their
/// range; measured in README "Performance"). Without those instructions oneDNN emulates bfloat16
/// and is slower than float32, hence kAuto.
enum class FcnPrecision {
  kFloat32,
  kBFloat16,
  kAuto,  ///< kBFloat16 where CpuHasFastBFloat16(), else kFloat32
};

/// "fp32" / "bf16" / "auto".
std::string FcnPrecisionName(FcnPrecision precision);
/// Inverse of FcnPrecisionName; throws std::invalid_argument naming the text.
FcnPrecision ParseFcnPrecision(const std::string& text);
/// kAuto becomes what this CPU runs fastest; the others are returned as they are.
FcnPrecision ResolveFcnPrecision(FcnPrecision precision);

/// Whether this CPU has bfloat16 dot-product instructions (the avx512_bf16 or amx_bf16 flags of
/// /proc/cpuinfo; false where that cannot be read).
bool CpuHasFastBFloat16();

}  // namespace tracepick::perception
