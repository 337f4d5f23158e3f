#pragma once

#include "tracepick/common/random_generator.h"
#include "tracepick/perception/camera_intrinsics.h"
#include "tracepick/perception/depth_image.h"

namespace tracepick::rendering {

/// A stereo depth camera's errors applied to a clean rendered depth image; defaults model an
/// Intel RealSense D435 / D435i (the thesis's camera). Sources: /work/shared/reference/
/// motion-hardware.md, section "RealSense depth noise", and Intel's "Tuning depth cameras for best
/// performance" guide quoted there.
struct DepthNoiseParams {
  /// Off: ApplyDepthNoise leaves the image untouched (and draws nothing from the generator).
  bool enabled = true;
  /// Stereo baseline B (m): 50 mm for the D435 / D435i (datasheet, as quoted in the reference).
  double baseline = 0.050;
  /// RMS disparity error (px) of the stereo matcher: ~0.08 on typical scenes, as low as 0.032 on
  /// well-textured ones (librealsense issue #3904, via the reference). The depth noise is Gaussian
  /// with sigma_z = subpixel z^2 / (fx B) (Intel's RMS-error formula; z and B in m, fx in px), e.g.
  /// ~0.9 mm at 0.5 m with fx = 424 px.
  double subpixel = 0.08;
  /// Minimum range (m): pixels with a true z below it read 0. 0.28 m is the D435's minimum Z at
  /// its full 1280 x 720 depth resolution (datasheet figure, not verified here); it shrinks with
  /// resolution (~0.11 m at low resolution, reference). 0 disables.
  double min_range = 0.28;
  /// Depth discontinuities (m): a pixel whose 4-neighbour's true depth differs by more than this
  /// is invalidated, on both sides of the jump, as stereo matching fails at occlusion boundaries
  /// (and on features only a pixel or two wide). A neighbour reading 0 is not a jump. <= 0 or inf
  /// disables.
  double edge_jump = 0.02;
  /// Extra pixels (Chebyshev radius) invalidated around each edge pixel; with the default 1 a jump
  /// loses a ~4 px band, like the few px a D435 loses at edges. >= 0.
  int edge_width = 1;
  /// Probability that any valid pixel independently drops to 0 (speckle holes). In [0, 1];
  /// 0 (the default) turns it off, as the dropout rate depends on texture and lighting.
  double dropout = 0.0;
  /// Quantisation step (m) of the output depth, as a Z16 stream stores integer multiples of its
  /// depth units (1 mm by default on a D435). 0 (the default) keeps float depths, since the
  /// consumers here read float metres.
  double depth_unit = 0.0;
};

/// Applies `p` to `depth` (a clean image from DepthRenderer, taken with intrinsics K): edge and
/// minimum-range invalidation use the clean depths, then Gaussian noise with the sigma above,
/// dropout and quantisation. Pixels that were 0 stay 0; a noisy depth that would fall to <= 0 reads
/// 0. Draws from `rng` in a fixed pixel order, so a seed reproduces the image. Throws
/// std::invalid_argument naming the field and value for an invalid parameter, a depth size that
/// differs from K's, or a null rng / depth.
void ApplyDepthNoise(const DepthNoiseParams& p, const perception::CameraIntrinsics& K,
                     RandomGenerator* rng, perception::DepthImage* depth);

}  // namespace tracepick::rendering
