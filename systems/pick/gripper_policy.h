#pragma once

#include <string>

namespace tracepick::pick {

/// Which gripper module the pick may use (gripper switching, thesis 4.3.1 and 6).
enum class GripperPolicy {
  kSuctionOnly,  ///< vacuum pad only
  kJawOnly,      ///< parallel jaw only
  /// Both candidate lists merged by predicted quality: the better tool for this part and spot
  /// (jaw qualities are weighed by GraspPlannerConfig::jaw_quality_weight).
  kBestQuality,
};

/// "suction-only", "jaw-only", "best-quality".
const char* to_string(GripperPolicy policy);
/// Parses the names above; throws std::invalid_argument naming the text and the choices.
GripperPolicy ParseGripperPolicy(const std::string& text);

/// How the vacuum pad size is chosen.
enum class PadPolicy {
  /// The largest pad (strongest hold) whose disc is flat at the candidate: each size's disc of
  /// depth pixels is fitted with a plane, L first, then M, then S (thesis 4.2.1: 30/10/6 mm).
  kAuto,
  kLarge,
  kMedium,
  kSmall,
};
/// "auto", "L", "M", "S".
const char* to_string(PadPolicy policy);
/// Parses "auto", "L"/"M"/"S" (or large/medium/small); std::invalid_argument otherwise.
PadPolicy ParsePadPolicy(const std::string& text);

}  // namespace tracepick::pick
