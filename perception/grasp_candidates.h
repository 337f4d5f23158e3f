#pragma once

#include <vector>

namespace tracepick::perception {

// The grasp-proposer contract. Every grasp proposer (the FCN of thesis 4.3.1, and the `pen` and
// `analytic` baselines of issue #8) is a block with these ports, so the pick diagram swaps one for
// another without rewiring:
//
//   depth (DepthImage)                ──▶ ┌──────────┐
//   intrinsics (CameraIntrinsics)     ──▶ │ proposer │ ──▶ top_k (GraspCandidates)
//   roi_center (vector 2: u, v px)    ──▶ └──────────┘
//
// roi_center is the operator's pen point in the image. top_k holds suction and parallel-jaw
// candidates in full-image pixels, best first; a list is empty when the proposer found nothing
// (ROI outside the image, no depth there) — a data failure is never an exception. Misuse (a depth
// image whose size is not the intrinsics', a non-finite ROI) throws std::invalid_argument naming
// the block. The downstream pose solver turns each candidate into a 3-D pose and tries them in order.
inline constexpr const char* kProposerDepthPort = "depth";
inline constexpr const char* kProposerIntrinsicsPort = "intrinsics";
inline constexpr const char* kProposerRoiCenterPort = "roi_center";
inline constexpr const char* kProposerTopKPort = "top_k";

/// A suction proposal in full-image pixels: where the pad centre goes, and the proposer's quality
/// (in [0, 1]) there. found == false when there was no suction model or no prediction.
struct SuctionCandidate {
  bool found{false};
  double u{0.0};
  double v{0.0};
  double quality{0.0};
};

/// A parallel-jaw proposal in full-image pixels: the jaw centre, the image-plane angle theta of
/// the closing direction (GraspRectangle convention: from +u towards +v, [-pi/2, pi/2)), the
/// opening width in px and the quality there.
struct GraspCandidate {
  bool found{false};
  double u{0.0};
  double v{0.0};
  double theta{0.0};
  double width_px{0.0};
  double quality{0.0};
};

/// The candidates of one proposal, each list best first (the best is the first entry).
struct GraspCandidates {
  std::vector<SuctionCandidate> suction;
  std::vector<GraspCandidate> grasp;
};

}  // namespace tracepick::perception
