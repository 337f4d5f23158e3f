#include "tracepick/systems/pick/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "tracepick/perception/camera_projection.h"
#include "tracepick/perception/face_clearance.h"

namespace tracepick::pick {
namespace {

// Half the width of a finger along the tcp's x axis (the URDF's finger boxes are 20 mm wide):
// how far a tilted fingertip's lower corner reaches beyond its centre.
constexpr double kFingerHalfWidth = 0.01;

std::string Mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.1f mm", metres * 1000.0);
  return buffer;
}

void RequirePositive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("GraspPlannerConfig: ") + field + " must be positive and finite, got " +
                                std::to_string(value));
  }
}

void RequireNonNegative(const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("GraspPlannerConfig: ") + field + " must be >= 0 and finite, got " +
                                std::to_string(value));
  }
}

Eigen::Isometry3d MovedAlongZ(const Eigen::Isometry3d& X, double distance) {
  Eigen::Isometry3d moved = X;
  moved.translation() += distance * X.linear().col(2);
  return moved;
}

// The surface the depth image shows on the camera ray through p_R (a 5 x 5 median of the depths
// there), in R; nullopt where p_R does not image into the frame or it has no depth there.
std::optional<Eigen::Vector3d> SeenOnRay(const Eigen::Vector3d& p_R, const plants::CameraFrame& frame) {
  const perception::PixelProjection pixel = perception::RobotPointToPixel(p_R, frame.X_RC, frame.intrinsics);
  if (!pixel.ok()) return std::nullopt;
  const int u = static_cast<int>(std::lround(pixel.uv.x())), v = static_cast<int>(std::lround(pixel.uv.y()));
  if (!frame.depth.Contains(u, v)) return std::nullopt;
  const float d = frame.depth.MedianDepth(u, v, 2);
  if (!(d > 0.0f) || !std::isfinite(d)) return std::nullopt;
  return perception::PixelToRobotPoint(pixel.uv.x(), pixel.uv.y(), d, frame.X_RC, frame.intrinsics);
}

// Where a pad of radius r (m) may go when it fits neither at the candidate nor on the rings around
// it: on each face under the candidate and the ring points (each face once), the
// pad_clearance_tries roomiest pixels with room for the pad's own circle within the search disc,
// a millimetre apart (neighbouring pixels would fail alike). They get the full check (plane,
// flatness, rim + margin) as any other position: room for the rim margin too would be stricter
// than that check, which lets a couple of rim points miss, and a 10 mm pad on a motor flange
// would never qualify.
std::vector<Eigen::Vector2d> RoomiestPadCentres(const plants::CameraFrame& frame, const Eigen::Vector2d& candidate,
                                                const std::vector<Eigen::Vector2d>& rings, double r, double px_per_m,
                                                const GraspPlannerConfig& config) {
  // Each seed's face in a window that covers the whole search disc around the candidate.
  const int window = static_cast<int>(std::ceil((2.0 * config.pad_search_radius + r) * px_per_m));
  std::vector<Eigen::Vector2d> seeds{candidate};
  seeds.insert(seeds.end(), rings.begin(), rings.end());
  std::vector<perception::FaceClearance> faces;
  for (const Eigen::Vector2d& seed : seeds) {
    const int su = static_cast<int>(std::lround(seed.x())), sv = static_cast<int>(std::lround(seed.y()));
    if (!frame.depth.IsValid(su, sv)) continue;
    if (std::any_of(faces.begin(), faces.end(), [&](const auto& f) { return f.Contains(su, sv); })) continue;
    faces.emplace_back(frame.depth, frame.intrinsics, su, sv, window, config.rim_tolerance, config.surface_region);
  }
  std::vector<Eigen::Vector2d> centres;
  for (const perception::FaceClearance& face : faces) {
    std::vector<Eigen::Vector2d> tried;
    for (const Eigen::Vector2i& pixel : face.CentresFor(r, candidate, config.pad_search_radius * px_per_m)) {
      if (static_cast<int>(tried.size()) >= config.pad_clearance_tries) break;
      const Eigen::Vector2d p = pixel.cast<double>();
      const auto near = [&](const Eigen::Vector2d& t) { return (t - p).norm() < 1e-3 * px_per_m; };
      if (std::any_of(tried.begin(), tried.end(), near)) continue;
      tried.push_back(p);
    }
    centres.insert(centres.end(), tried.begin(), tried.end());
  }
  return centres;
}

}  // namespace

std::string GraspPlan::GripperName() const {
  if (tool == GraspTool::kJaw) return "jaw";
  return std::string("suction_") + plants::PadName(pad);
}

const char* to_string(GraspPlans::Status status) {
  switch (status) {
    case GraspPlans::Status::kOk: return "ok";
    case GraspPlans::Status::kNoFrame: return "no camera frame";
    case GraspPlans::Status::kNoCandidates: return "no candidates";
    case GraspPlans::Status::kNoFeasible: return "no feasible grasp";
  }
  return "?";
}

void GraspPlannerConfig::Validate() const {
  RequireNonNegative("jaw_quality_weight", jaw_quality_weight);
  RequirePositive("pre_grasp_distance", pre_grasp_distance);
  RequireNonNegative("descent_distance", descent_distance);
  RequirePositive("max_roi_distance", max_roi_distance);
  RequirePositive("max_roi_height_step", max_roi_height_step);
  RequireNonNegative("max_roi_surface_distance", max_roi_surface_distance);
  RequireNonNegative("floor_clearance", floor_clearance);
  if (std::isinf(floor_z)) throw std::invalid_argument("GraspPlannerConfig: floor_z must be finite or NaN (unknown)");
  surface_region.Validate();
  RequireNonNegative("min_pad_holding_force", min_pad_holding_force);
  RequirePositive("pad_pressure_difference", pad_pressure_difference);
  if (!(std::abs(suction_press) <= 0.005)) {
    throw std::invalid_argument("GraspPlannerConfig: suction_press must be within +-5 mm, got " + std::to_string(suction_press));
  }
  RequireNonNegative("suction_max_tilt", suction_max_tilt);
  if (suction_max_tilt >= 0.5 || suction_tilt_directions < 0) {
    throw std::invalid_argument("GraspPlannerConfig: suction_max_tilt must be < 0.5 rad and suction_tilt_directions >= 0");
  }
  RequirePositive("pad_flatness_rms", pad_flatness_rms);
  RequireNonNegative("pad_search_radius", pad_search_radius);
  RequirePositive("pad_search_step", pad_search_step);
  if (pad_search_directions < 1) {
    throw std::invalid_argument("GraspPlannerConfig: pad_search_directions must be >= 1, got " +
                                std::to_string(pad_search_directions));
  }
  if (pad_clearance_tries < 0) {
    throw std::invalid_argument("GraspPlannerConfig: pad_clearance_tries must be >= 0, got " +
                                std::to_string(pad_clearance_tries));
  }
  RequireNonNegative("small_pad_room_radius", small_pad_room_radius);
  if (!(pad_weight_medium > 0.0 && pad_weight_medium <= 1.0 && pad_weight_small > 0.0 && pad_weight_small <= 1.0)) {
    throw std::invalid_argument("GraspPlannerConfig: pad_weight_medium and pad_weight_small must be in (0, 1], got " +
                                std::to_string(pad_weight_medium) + " and " + std::to_string(pad_weight_small));
  }
  if (!(pad_min_inlier_share > 0.0 && pad_min_inlier_share <= 1.0)) {
    throw std::invalid_argument("GraspPlannerConfig: pad_min_inlier_share must be in (0, 1], got " +
                                std::to_string(pad_min_inlier_share));
  }
  if (rim_samples < 3) throw std::invalid_argument("GraspPlannerConfig: rim_samples must be >= 3");
  RequirePositive("rim_tolerance", rim_tolerance);
  RequireNonNegative("rim_margin", rim_margin);
  if (rim_max_misses < 0 || rim_max_misses >= rim_samples) {
    throw std::invalid_argument("GraspPlannerConfig: rim_max_misses must be in [0, rim_samples)");
  }
  RequireNonNegative("jaw_clearance", jaw_clearance);
  RequireNonNegative("jaw_angle_step", jaw_angle_step);
  RequireNonNegative("jaw_angle_gain", jaw_angle_gain);
  RequireNonNegative("jaw_min_clearance", jaw_min_clearance);
  RequirePositive("jaw_max_opening", jaw_max_opening);
  RequirePositive("jaw_max_grip_depth", jaw_max_grip_depth);
  RequireNonNegative("jaw_min_grip_depth", jaw_min_grip_depth);
  if (jaw_min_grip_depth > jaw_max_grip_depth) {
    throw std::invalid_argument("GraspPlannerConfig: jaw_min_grip_depth exceeds jaw_max_grip_depth");
  }
  RequireNonNegative("jaw_floor_clearance", jaw_floor_clearance);
  if (!(jaw_max_tilt >= 0.0 && jaw_max_tilt < 0.6)) {
    throw std::invalid_argument("GraspPlannerConfig: jaw_max_tilt must be in [0, 0.6) rad, got " + std::to_string(jaw_max_tilt));
  }
  if (max_candidates < 1) throw std::invalid_argument("GraspPlannerConfig: max_candidates must be >= 1");
  if (max_plans < 1) throw std::invalid_argument("GraspPlannerConfig: max_plans must be >= 1");
  GraspPoseSolver check(pose);  // validates the pose solver settings
  scene_clearance.Validate();
}

double GraspPlanner::PadWeight(plants::PadSize pad) const {
  switch (pad) {
    case plants::PadSize::kLarge: return 1.0;
    case plants::PadSize::kMedium: return config_.pad_weight_medium;
    case plants::PadSize::kSmall: return config_.pad_weight_small;
  }
  return 1.0;
}

struct GraspPlanner::Option {
  bool jaw{false};
  int index{0};
  double score{0.0};
};

GraspPlanner::GraspPlanner(std::shared_ptr<const PickMotionPlanner> motion, GraspPlannerConfig config)
    : motion_(std::move(motion)), config_(std::move(config)) {
  if (!motion_) throw std::invalid_argument("GraspPlanner: the motion planner is null");
  config_.Validate();
  // Both frames are fixed on the gripper body: any configuration gives the same offset.
  const motion::Vector6d q0 = motion::Vector6d::Zero();
  X_TS_ = motion_->CalcFramePose("tcp", q0).inverse() * motion_->CalcFramePose("tcp_s", q0);
  if (config_.check_scene_clearance) {
    scene_ = std::make_shared<const DepthClearanceChecker>(motion_->model(), config_.scene_clearance);
  }
  DeclareAbstractInputPort("candidates", perception::GraspCandidates{});
  DeclareAbstractInputPort(plants::port_names::kCameraFrame, plants::CameraFrame{});
  DeclareVectorInputPort("q", 6);
  DeclareVectorInputPort("roi_center", 2, systems::InputPortOptions{false});
  DeclareAbstractOutputPort("plans", &GraspPlanner::CalcPlans);
}

void GraspPlanner::CalcPlans(const systems::Context& context, GraspPlans* plans) const {
  const auto& candidates = get_input_port(0).Eval<perception::GraspCandidates>(context);
  auto frame = std::make_shared<const plants::CameraFrame>(get_input_port(1).Eval<plants::CameraFrame>(context));
  const motion::Vector6d q = get_input_port(2).Eval(context);
  std::optional<Eigen::Vector2d> roi;
  if (get_input_port(3).HasValue(context)) roi = Eigen::Vector2d(get_input_port(3).Eval(context));
  *plans = Plan(candidates, std::move(frame), q, roi);
}

GraspPlans GraspPlanner::Plan(const perception::GraspCandidates& candidates,
                              std::shared_ptr<const plants::CameraFrame> frame, const motion::Vector6d& q,
                              std::optional<Eigen::Vector2d> roi_center) const {
  GraspPlans result;
  result.frame = frame;
  if (!frame || frame->depth.width() <= 1 || frame->depth.CountValid() == 0) {
    result.status = GraspPlans::Status::kNoFrame;
    result.message = "the camera frame holds no depth (dropped frame)";
    return result;
  }
  // The policy's order of candidates.
  std::vector<Option> options;
  const bool suction = config_.gripper != GripperPolicy::kJawOnly;
  const bool jaw = config_.gripper != GripperPolicy::kSuctionOnly;
  std::vector<std::optional<PadFit>> fits(candidates.suction.size());
  std::vector<std::string> fit_why(candidates.suction.size());
  if (suction) {
    for (int i = 0; i < static_cast<int>(candidates.suction.size()) && i < config_.max_candidates; ++i) {
      if (!candidates.suction[i].found) continue;
      // The pad is fitted first (cheap): a candidate only a small pad fits ranks below one the
      // large pad fits (PadWeight), before any motion is planned.
      fits[i] = FitPad(candidates.suction[i], *frame, &fit_why[i]);
      const double weight = fits[i] ? PadWeight(fits[i]->pad) : 1.0;
      options.push_back({false, i, candidates.suction[i].quality * weight});
    }
  }
  if (jaw) {
    for (int i = 0; i < static_cast<int>(candidates.grasp.size()) && i < config_.max_candidates; ++i) {
      if (candidates.grasp[i].found) {
        options.push_back({true, i, candidates.grasp[i].quality * config_.jaw_quality_weight});
      }
    }
  }
  // Stable: equal scores keep proposer order, suction before jaw.
  std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.score > b.score; });
  if (options.empty()) {
    result.status = GraspPlans::Status::kNoCandidates;
    result.message = std::string("the proposer gave no candidate the gripper policy '") +
                     to_string(config_.gripper) + "' may use";
    return result;
  }
  // The surface point the operator touched (the near depths around the ROI pixel), if known, and
  // the face it lies on.
  std::optional<Eigen::Vector3d> roi_point;
  std::optional<perception::SurfaceRegion> roi_region;
  if (roi_center && roi_center->allFinite()) {
    const int u = static_cast<int>(std::lround(roi_center->x())), v = static_cast<int>(std::lround(roi_center->y()));
    // The near tenth of the depths within 8 px (~9 mm at 0.45 m) of the pixel: the touched
    // part's surface, not the floor seen through a bore or past an edge the pen point lies
    // close to (the tracker's few millimetres of error put it there often), and not a lone
    // speckle.
    struct Sample {
      float depth;
      int u, v;
    };
    std::vector<Sample> samples;
    for (int dv = -8; dv <= 8; ++dv) {
      for (int du = -8; du <= 8; ++du) {
        if (du * du + dv * dv <= 64 && frame->depth.IsValid(u + du, v + dv)) {
          samples.push_back({frame->depth(u + du, v + dv), u + du, v + dv});
        }
      }
    }
    if (!samples.empty()) {
      auto near = samples.begin() + static_cast<std::ptrdiff_t>(samples.size() / 10);
      std::nth_element(samples.begin(), near, samples.end(),
                       [](const Sample& a, const Sample& b) { return a.depth < b.depth; });
      roi_point = perception::PixelToRobotPoint(roi_center->x(), roi_center->y(), near->depth, frame->X_RC,
                                                frame->intrinsics);
      perception::SurfaceRegionOptions region = config_.surface_region;
      region.max_radius_px = static_cast<int>(std::ceil(config_.max_roi_surface_distance * frame->intrinsics.fx() / near->depth));
      roi_region.emplace(frame->depth, near->u, near->v, region);
    }
  }
  // Why a surface point (at pixel u, v) is not on the touched part (on the bin floor, too far,
  // or a step to another surface), or "".
  const auto off_roi = [&](const Eigen::Vector3d& p_RS, double u, double v) -> std::string {
    if (p_RS.z() < config_.floor_z + config_.floor_clearance) {
      return "on the bin floor (" + Mm(p_RS.z() - config_.floor_z) + " above it): not on a part";
    }
    if (!roi_point) return "";
    const double distance = (p_RS - *roi_point).norm();
    if (distance > config_.max_roi_distance &&
        !(distance <= config_.max_roi_surface_distance &&
          roi_region->Contains(static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v))))) {
      return Mm(distance) + " from the touched point (more than " + Mm(config_.max_roi_distance) +
             ", and not on the touched surface within " + Mm(config_.max_roi_surface_distance) + "): likely another part";
    }
    if (std::abs(p_RS.z() - roi_point->z()) > config_.max_roi_height_step) {
      return Mm(p_RS.z() - roi_point->z()) + " above the touched point (more than +-" +
             Mm(config_.max_roi_height_step) + "): another surface";
    }
    return "";
  };
  // A suction candidate with its pad fit. The pad's point is the fitted one: refused before any
  // IK when it is off the part.
  const auto plan_suction = [&](const perception::SuctionCandidate& c, int index, const std::optional<PadFit>& fit,
                                const std::string& no_fit, std::string* why) -> std::optional<GraspPlan> {
    if (!fit) {
      *why = no_fit;
      return std::nullopt;
    }
    if (!(*why = off_roi(fit->solved.p_RT, fit->u, fit->v)).empty()) return std::nullopt;
    return PlanSuction(c, index, *fit, *frame, q, why);
  };
  for (const Option& option : options) {
    if (static_cast<int>(result.plans.size()) >= config_.max_plans) break;
    std::string why;
    std::optional<GraspPlan> plan;
    if (option.jaw) {
      plan = PlanJaw(candidates.grasp[option.index], option.index, *frame, q, &why);
      // The jaw's surface point is known only once solved.
      if (plan && !(why = off_roi(plan->p_RS, plan->u, plan->v)).empty()) plan.reset();
    } else {
      plan = plan_suction(candidates.suction[option.index], option.index, fits[option.index], fit_why[option.index], &why);
    }
    if (plan) {
      plan->score = option.score;
      result.plans.push_back(std::move(*plan));
    } else {
      result.rejected.push_back(std::string(option.jaw ? "jaw" : "suction") + " candidate " +
                                std::to_string(option.index) + ": " + why);
    }
  }
  // Last, the point the operator touched, unless a proposed pad was already tried there: a
  // network's peak on the floor beside a thin plate, or a pad that failed to seal, should not
  // lose a part the operator pointed at.
  if (suction && config_.touched_point_fallback && roi_center && roi_center->allFinite() &&
      static_cast<int>(result.plans.size()) < config_.max_plans) {
    const perception::SuctionCandidate touched{true, roi_center->x(), roi_center->y(), 0.0};
    bool proposed = false;
    for (const perception::SuctionCandidate& c : candidates.suction) {
      proposed = proposed || (c.found && std::hypot(c.u - touched.u, c.v - touched.v) <= 2.0);
    }
    if (!proposed) {
      std::string no_fit, why;
      const std::optional<PadFit> fit = FitPad(touched, *frame, &no_fit);
      std::optional<GraspPlan> plan = plan_suction(touched, -1, fit, no_fit, &why);
      if (plan) {
        plan->score = 0.0;
        result.plans.push_back(std::move(*plan));
      } else {
        result.rejected.push_back("the touched point: " + why);
      }
    }
  }
  if (result.plans.empty()) {
    result.status = GraspPlans::Status::kNoFeasible;
    result.message = "no candidate is executable";
    for (std::size_t i = 0; i < result.rejected.size(); ++i) {
      result.message += (i == 0 ? " (" : " | ") + result.rejected[i];
    }
    if (!result.rejected.empty()) result.message += ")";
    return result;
  }
  result.status = GraspPlans::Status::kOk;
  result.message = "ok";
  return result;
}

std::optional<GraspPlanner::PadFit> GraspPlanner::FitPad(const perception::SuctionCandidate& c,
                                                         const plants::CameraFrame& frame, std::string* why) const {
  std::vector<plants::PadSize> pads;
  switch (config_.pad) {
    case PadPolicy::kAuto: pads = {plants::PadSize::kLarge, plants::PadSize::kMedium, plants::PadSize::kSmall}; break;
    case PadPolicy::kLarge: pads = {plants::PadSize::kLarge}; break;
    case PadPolicy::kMedium: pads = {plants::PadSize::kMedium}; break;
    case PadPolicy::kSmall: pads = {plants::PadSize::kSmall}; break;
  }
  // Pixels per metre at the candidate's depth, for the local search.
  const float d0 = frame.depth.Contains(static_cast<int>(std::lround(c.u)), static_cast<int>(std::lround(c.v)))
                       ? frame.depth.MedianDepth(static_cast<int>(std::lround(c.u)), static_cast<int>(std::lround(c.v)), 3)
                       : 0.0f;
  const double px_per_m = d0 > 0.0f ? frame.intrinsics.fx() / d0 : 0.0;
  // The rings around the candidate's pixel, nearest first.
  std::vector<Eigen::Vector2d> rings;
  for (double ring = config_.pad_search_step; px_per_m > 0.0 && ring <= config_.pad_search_radius + 1e-9;
       ring += config_.pad_search_step) {
    for (int k = 0; k < config_.pad_search_directions; ++k) {
      const double a = 2.0 * M_PI * k / config_.pad_search_directions;
      rings.emplace_back(c.u + ring * px_per_m * std::cos(a), c.v + ring * px_per_m * std::sin(a));
    }
  }
  std::string reasons;
  // First every pad at the candidate and on the rings around it; only where none fits there, the
  // clearance search (below), so a pad that fitted before keeps its place.
  const bool clearance_search = !rings.empty() && config_.pad_clearance_tries > 0;
  for (const bool by_clearance : {false, true}) {
    if (by_clearance && !clearance_search) break;
    for (const plants::PadSize pad : pads) {
      const double r = 0.5 * plants::PadDiameter(pad);
      const std::string name = std::string("pad ") + plants::PadName(pad);
      if (M_PI * r * r * config_.pad_pressure_difference < config_.min_pad_holding_force) {
        if (!by_clearance) reasons += name + ": too weak for the heaviest part; ";
        continue;
      }
      GraspPoseSolverConfig pose = config_.pose;
      pose.tool = GraspTool::kSuction;
      pose.radius_unit = RadiusUnit::kMetres;
      pose.neighbourhood_radius = r;
      pose.pre_grasp_offset = config_.pre_grasp_distance;
      const GraspPoseSolver solver(pose);
      // Where the pad fits: the candidate's pixel, or else the nearest of a few rings around it (a
      // network's peak a few millimetres from an edge or a bore is still the right face).
      std::string first_why;
      const auto fits = [&](double u, double v) -> std::optional<PadFit> {
        std::string failed;
        const GraspPoseResult solved = solver.Solve(u, v, frame.depth, frame.intrinsics, frame.X_RC);
        if (!solved.ok()) {
          failed = solved.reason();
        } else if (solved.p_RT.z() < config_.floor_z + config_.floor_clearance) {
          // Not a fit on a part: a wide pad searched around a small face (a motor standing on end)
          // finds the floor beside it, and the smaller pads must still be tried on the face.
          failed = "fits only on the bin floor";
        } else {
          const double share = solved.num_valid > 0 ? static_cast<double>(solved.num_inliers) / solved.num_valid : 0.0;
          const int misses = CountRimMisses(solved, r + config_.rim_margin, frame);
          if (config_.pad == PadPolicy::kAuto &&
              (solved.plane_rms > config_.pad_flatness_rms || share < config_.pad_min_inlier_share)) {
            failed = "not flat (plane RMS " + Mm(solved.plane_rms) + ", " + std::to_string(static_cast<int>(100 * share)) +
                     " % inliers)";
          } else if (misses > config_.rim_max_misses) {
            failed = std::to_string(misses) + " of " + std::to_string(config_.rim_samples) + " rim points off the surface";
          } else {
            return PadFit{pad, u, v, solved};
          }
        }
        if (first_why.empty()) first_why = failed;
        return std::nullopt;
      };
      // A pad as wide as the room circle takes the first fit; a smaller one the fit whose room
      // circle misses the surface least, stopping at one that misses nowhere.
      const bool wants_room = r + 1e-9 < config_.small_pad_room_radius;
      std::optional<PadFit> best;
      int best_misses = 0;
      const auto consider = [&](double u, double v) {  // true: stop searching
        std::optional<PadFit> fit = fits(u, v);
        if (!fit) return false;
        if (!wants_room) {
          best = std::move(fit);
          return true;
        }
        const int misses = CountRimMisses(fit->solved, config_.small_pad_room_radius + config_.rim_margin, frame);
        // Farther positions must miss clearly less: a point or two is pixel rounding, not room.
        if (!best || misses < best_misses - 2) {
          best = std::move(fit);
          best_misses = misses;
        }
        return best_misses == 0;
      };
      bool done = false;
      if (!by_clearance) {
        done = consider(c.u, c.v);
        for (std::size_t i = 0; i < rings.size() && !done; ++i) done = consider(rings[i].x(), rings[i].y());
      }
      if (by_clearance) {
        for (const Eigen::Vector2d& p : RoomiestPadCentres(frame, {c.u, c.v}, rings, r, px_per_m, config_)) {
          if (done) break;
          done = consider(p.x(), p.y());
        }
      }
      if (best) return best;
      if (!by_clearance) reasons += name + ": " + first_why + "; ";
    }
  }
  *why = reasons.empty() ? "no pad fits" : reasons.substr(0, reasons.size() - 2);
  return std::nullopt;
}

std::optional<GraspPlan> GraspPlanner::PlanSuction(const perception::SuctionCandidate& c, int index,
                                                   const PadFit& fit, const plants::CameraFrame& frame,
                                                   const motion::Vector6d& q, std::string* why) const {
  const GraspPoseResult& solved = fit.solved;
  GraspPlan plan;
  plan.tool = GraspTool::kSuction;
  plan.pad = fit.pad;
  plan.candidate = index;
  plan.u = fit.u;
  plan.v = fit.v;
  plan.quality = c.quality;
  plan.p_RS = solved.p_RT;
  plan.normal_R = solved.normal_R;
  plan.X_RT = MovedAlongZ(solved.X_RT, config_.suction_press);
  plan.X_RT_pre = MovedAlongZ(solved.X_RT, -config_.pre_grasp_distance);
  std::string motion_why;
  if (FinishPlan(q, Yaw::kFree, frame, &plan, &motion_why)) return plan;
  // Blocked (a bin wall or a part next to the target): tilt the approach about the pad centre,
  // within what the pad's seal tolerates, in a few directions.
  for (int k = 0; k < config_.suction_tilt_directions && config_.suction_max_tilt > 0.0; ++k) {
    const double a = 2.0 * M_PI * k / config_.suction_tilt_directions;
    const Eigen::AngleAxisd tilt(config_.suction_max_tilt, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    GraspPlan tilted = plan;
    const Eigen::Isometry3d X_RS = solved.X_RT * tilt;  // tilted about the surface point
    tilted.X_RT = MovedAlongZ(X_RS, config_.suction_press);
    tilted.X_RT_pre = MovedAlongZ(X_RS, -config_.pre_grasp_distance);
    std::string tilted_why;
    if (FinishPlan(q, Yaw::kFree, frame, &tilted, &tilted_why)) return tilted;
  }
  *why = std::string("pad ") + plants::PadName(fit.pad) + ": " + motion_why;
  return std::nullopt;
}

std::optional<GraspPlan> GraspPlanner::PlanJaw(const perception::GraspCandidate& c, int index,
                                               const plants::CameraFrame& frame, const motion::Vector6d& q,
                                               std::string* why) const {
  GraspPoseSolverConfig pose = config_.pose;
  pose.tool = GraspTool::kJaw;
  pose.pre_grasp_offset = config_.pre_grasp_distance;
  const GraspPoseSolver solver(pose);
  // The closing directions tried: the proposed one, then every jaw_angle_step up to a quarter turn
  // either way, nearest first; each with the part's width across it, measured in the depth image
  // where both edges lie within the jaw's reach (else the proposer's width, in image pixels).
  struct Section {
    double theta;
    GraspPoseResult solved;
    std::optional<double> measured;
    double width;
  };
  std::vector<Section> sections;
  std::vector<double> turns{0.0};
  for (double turn = config_.jaw_angle_step; config_.jaw_angle_step > 0.0 && turn <= M_PI / 2 + 1e-9;
       turn += config_.jaw_angle_step) {
    turns.push_back(turn);
    if (turn < M_PI / 2 - 1e-9) turns.push_back(-turn);  // a quarter turn either way is one angle
  }
  for (const double turn : turns) {
    const GraspPoseResult solved = solver.Solve(c.u, c.v, frame.depth, frame.intrinsics, frame.X_RC, c.theta + turn);
    if (!solved.ok()) {
      if (turn == 0.0) {
        *why = solved.reason();
        return std::nullopt;
      }
      continue;
    }
    const std::optional<double> measured = MeasureJawWidth(solved, frame);
    if (turn != 0.0 && !measured) continue;  // only a measured section competes with the proposed one
    sections.push_back({c.theta + turn, solved, measured,
                        measured ? *measured : c.width_px * solved.depth / frame.intrinsics.fx()});
  }
  // Narrowest first, in steps of jaw_angle_gain (within a step, the nearest to the proposed angle):
  // a proposed angle off a lying cylinder's cross-section (the grasp network's often is) crosses
  // it obliquely, wider than it is, and the fingers land on it; where the part is as wide every
  // way (a motor standing), another angle may leave the fingers room between the neighbours.
  const auto step = [&](const Section& s) {
    return config_.jaw_angle_gain > 0.0 ? std::floor(s.width / config_.jaw_angle_gain) : s.width;
  };
  std::stable_sort(sections.begin(), sections.end(),
                   [&](const Section& a, const Section& b) { return step(a) < step(b); });
  std::string first_why;
  for (const Section& section : sections) {
    std::string failed;
    if (section.width > config_.jaw_max_opening - config_.jaw_min_clearance) {
      failed = "part " + Mm(section.width) + " wide" + (section.measured ? " (measured)" : "") +
               ": too wide for the jaw (" + Mm(config_.jaw_max_opening) + " opening)";
    } else {
      // The jaw opens fully where the scene leaves room (the most clearance for a part the camera
      // sees a little too narrow: its edges fall off into invalid depth), else just wide enough.
      const double narrow = std::min(config_.jaw_max_opening, section.width + 2.0 * config_.jaw_clearance);
      std::vector<double> openings{config_.jaw_max_opening};
      if (narrow < config_.jaw_max_opening) openings.push_back(narrow);
      for (const double opening : openings) {
        if (auto plan = PlanJawOpening(c, index, section.solved, section.theta, opening, frame, q, &failed)) return plan;
      }
    }
    if (first_why.empty()) first_why = failed;
  }
  *why = first_why;
  return std::nullopt;
}

std::optional<GraspPlan> GraspPlanner::PlanJawOpening(const perception::GraspCandidate& c, int index,
                                                      const GraspPoseResult& solved, double theta, double opening,
                                                      const plants::CameraFrame& frame, const motion::Vector6d& q,
                                                      std::string* why) const {
  const Eigen::Vector3d closing = solved.X_RT.linear().col(0);
  const Eigen::Vector3d n = solved.normal_R;
  // Grip depth: the fingers go down beside the part as far as the depth image shows free space
  // at their landing spots (a hole counts as free), at most jaw_max_grip_depth.
  double finger_depth = config_.jaw_max_grip_depth;
  for (const double side : {-1.0, 1.0}) {
    const std::optional<Eigen::Vector3d> below = SeenOnRay(solved.p_RT + side * (0.5 * opening + 0.005) * closing, frame);
    if (below) finger_depth = std::min(finger_depth, -(*below - solved.p_RT).dot(n) - config_.jaw_floor_clearance);
  }
  // The solver's x axis is the closing direction; the fingers of the UR10 model close along the
  // tcp frame's y axis: turn the target by -90 deg about z. The grip goes no deeper than leaves the
  // vacuum pad beside the fingers (its lip reaches lower than their tips) clear of what the depth
  // image shows under it: the floor beside a low part, a bin wall, the far end of a long part.
  // Turned half a turn, the jaw grips the same but has the pad on the other side.
  const Eigen::Isometry3d X_tcp0 = solved.X_RT * Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d X_turned = X_tcp0 * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ());
  const auto depth_with_pad = [&](const Eigen::Isometry3d& X_tcp) {
    const Eigen::Vector3d pad_tip = (X_tcp * X_TS_).translation();
    const std::optional<Eigen::Vector3d> below = SeenOnRay(pad_tip, frame);
    return below ? std::min(finger_depth, (pad_tip - *below).dot(n) - config_.jaw_floor_clearance) : finger_depth;
  };
  const double depth = depth_with_pad(X_tcp0), depth_turned = depth_with_pad(X_turned);
  // The plan gripping at X_grip, grip_depth below the surface point, from X_pre.
  const auto make_at = [&](const Eigen::Isometry3d& X_grip, const Eigen::Isometry3d& X_pre, double grip_depth, Yaw yaw,
                           std::string* failed) -> std::optional<GraspPlan> {
    GraspPlan plan;
    plan.tool = GraspTool::kJaw;
    plan.candidate = index;
    plan.u = c.u;
    plan.v = c.v;
    plan.theta = theta;
    plan.quality = c.quality;
    plan.p_RS = solved.p_RT;
    plan.normal_R = n;
    plan.jaw_opening_m = std::max(opening, 0.005);
    plan.grip_depth_m = grip_depth;
    plan.X_RT = X_grip;
    plan.X_RT_pre = X_pre;
    if (!FinishPlan(q, yaw, frame, &plan, failed)) return std::nullopt;
    return plan;
  };
  // Upright at the surface pose X_tcp.
  const auto make = [&](const Eigen::Isometry3d& X_tcp, double grip_depth, Yaw yaw) {
    return make_at(MovedAlongZ(X_tcp, grip_depth), MovedAlongZ(X_tcp, -config_.pre_grasp_distance), grip_depth, yaw, why);
  };
  const double least = config_.jaw_min_grip_depth;
  if (depth < least && depth_turned < least) {
    *why = "no room for the fingers beside the part, or for the pad beside them (" +
           Mm(std::max({depth, depth_turned, 0.0})) + " deep, either way round)";
    return std::nullopt;
  }
  if (depth >= least) {
    // The IK takes the half turn nearest the arm; its pad must have the room too.
    if (std::optional<GraspPlan> plan = make(X_tcp0, depth, Yaw::kHalfTurn)) {
      const bool turned = plan->X_RT.linear().col(0).dot(X_tcp0.linear().col(0)) < 0.0;
      if (!turned || depth_turned >= depth - 1e-9) return plan;
      if (depth_turned >= least) {
        if (auto shallower = make(X_turned, depth_turned, Yaw::kExact)) return shallower;
      }
      if (auto exact = make(X_tcp0, depth, Yaw::kExact)) return exact;
    }
  } else if (auto turned = make(X_turned, depth_turned, Yaw::kExact)) {
    return turned;
  }
  if (!(config_.jaw_max_tilt > 0.0)) return std::nullopt;
  // Upright, the gripper body meets a wall or a neighbour: lean it away, about the closing axis
  // (tcp y) through the grip, each half-turn either way. The fingertips' lower corners go
  // half a finger's width x sin(tilt) deeper; the pad beside them is checked where it ends up.
  const std::string upright_why = *why;
  const double s = std::sin(config_.jaw_max_tilt);
  for (const double tilt : {config_.jaw_max_tilt, -config_.jaw_max_tilt}) {
    for (const auto& [X_tcp, room] : {std::pair{X_tcp0, depth}, std::pair{X_turned, depth_turned}}) {
      const double grip_depth = room - kFingerHalfWidth * s;
      if (grip_depth < least) continue;
      const Eigen::Isometry3d X_grip = MovedAlongZ(X_tcp, grip_depth) * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY());
      const Eigen::Vector3d pad_tip = (X_grip * X_TS_).translation();
      const std::optional<Eigen::Vector3d> below = SeenOnRay(pad_tip, frame);
      if (below && (pad_tip - *below).dot(n) < config_.jaw_floor_clearance) continue;
      std::string ignored;
      if (auto plan = make_at(X_grip, MovedAlongZ(X_grip, -(grip_depth + config_.pre_grasp_distance)), grip_depth,
                              Yaw::kExact, &ignored)) {
        return plan;
      }
    }
  }
  *why = upright_why + " (and tilted " + std::to_string(static_cast<int>(std::lround(config_.jaw_max_tilt * 180.0 / M_PI))) +
         " deg either way)";
  return std::nullopt;
}

std::optional<double> GraspPlanner::MeasureJawWidth(const GraspPoseResult& solved, const plants::CameraFrame& frame) const {
  // Walk out from the surface point along the closing direction, both ways, in 1 mm steps: the
  // part ends where the depth image shows nothing higher than jaw_max_grip_depth below the point
  // (the fingers pass below that) or no depth at all (sensors lose the depth at edges). A cylinder
  // lying across the jaw so measures its diameter, where the fingers must pass, not the top's
  // flat strip.
  const Eigen::Vector3d closing = solved.X_RT.linear().col(0);
  const double reach = 0.5 * config_.jaw_max_opening + 0.005;
  constexpr double kStep = 0.001;
  double width = 0.0;
  for (const double side : {-1.0, 1.0}) {
    double extent = -1.0;
    for (double s = kStep; s <= reach + 1e-9; s += kStep) {
      const Eigen::Vector3d p = solved.p_RT + side * s * closing;
      const perception::PixelProjection pixel = perception::RobotPointToPixel(p, frame.X_RC, frame.intrinsics);
      if (!pixel.ok()) break;
      const int u = static_cast<int>(std::lround(pixel.uv.x())), v = static_cast<int>(std::lround(pixel.uv.y()));
      if (!frame.depth.Contains(u, v)) break;
      const float d = frame.depth.MedianDepth(u, v, 1);
      if (!(d > 0.0f) || !std::isfinite(d)) {
        extent = s;  // unknown: the part may reach this far
        break;
      }
      const Eigen::Vector3d seen = perception::PixelToRobotPoint(pixel.uv.x(), pixel.uv.y(), d, frame.X_RC, frame.intrinsics);
      if ((seen - solved.p_RT).dot(solved.normal_R) < -config_.jaw_max_grip_depth) {
        extent = s - kStep;
        break;
      }
    }
    if (extent < 0.0) return std::nullopt;  // no edge within reach (or the image ends)
    width += extent;
  }
  return width;
}

int GraspPlanner::CountRimMisses(const GraspPoseResult& solved, double radius, const plants::CameraFrame& frame) const {
  const Eigen::Vector3d x = solved.X_RT.linear().col(0), y = solved.X_RT.linear().col(1);
  int misses = 0;
  std::vector<double> heights;  // of the seen rim points above the fitted plane, m
  heights.reserve(static_cast<size_t>(config_.rim_samples));
  for (int k = 0; k < config_.rim_samples; ++k) {
    const double a = 2.0 * M_PI * k / config_.rim_samples;
    const Eigen::Vector3d rim = solved.p_RT + radius * (std::cos(a) * x + std::sin(a) * y);
    const perception::PixelProjection pixel = perception::RobotPointToPixel(rim, frame.X_RC, frame.intrinsics);
    const int u = static_cast<int>(std::lround(pixel.uv.x())), v = static_cast<int>(std::lround(pixel.uv.y()));
    if (!pixel.ok() || !frame.depth.Contains(u, v)) {
      ++misses;
      continue;
    }
    const float d = frame.depth.MedianDepth(u, v, 1);
    if (!(d > 0.0f) || !std::isfinite(d)) {
      ++misses;
      continue;
    }
    const Eigen::Vector3d seen = perception::PixelToRobotPoint(pixel.uv.x(), pixel.uv.y(), d, frame.X_RC, frame.intrinsics);
    heights.push_back((seen - solved.p_RT).dot(solved.normal_R));
  }
  if (heights.empty()) return misses;
  // Measured from the plane through the rim's median point, not through the pad's centre: the
  // plant's seal test fits a plane to the rim, so a lip on a curved side (a lying motor) seals
  // although its rim dips below the tangent plane; a rim that runs off an edge still misses.
  std::vector<double> sorted = heights;
  const auto middle = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), middle, sorted.end());
  const double offset = *middle;
  for (const double h : heights) {
    if (std::abs(h - offset) > config_.rim_tolerance) ++misses;
  }
  return misses;
}

bool GraspPlanner::FinishPlan(const motion::Vector6d& q, Yaw yaw, const plants::CameraFrame& frame,
                              GraspPlan* plan, std::string* why) const {
  GraspPlan first = *plan;
  bool solved = false;
  if (FinishPlanAtYaw(q, yaw, frame, &first, &solved, why)) {
    *plan = std::move(first);
    return true;
  }
  if (yaw != Yaw::kFree || !solved) return false;
  // The IK's yaw (nearest the arm's) reaches the pose, but its approach or the seen scene refuses
  // it (fingers or camera in a housing's cavity wall, on a neighbour): a pad does not care
  // about its yaw, so the other yaw samples are tried, nearest first.
  const int n = std::max(1, motion_->options().free_yaw_samples);
  for (int step = 1; 2 * step <= n; ++step) {
    for (const int sign : {1, -1}) {
      if (sign < 0 && 2 * step == n) continue;  // the half turn once
      GraspPlan turned = first;
      const Eigen::Matrix3d yaw = Eigen::AngleAxisd(sign * 2.0 * M_PI * step / n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      turned.X_RT_pre.linear() = first.X_RT_pre.linear() * yaw;
      turned.X_RT.linear() = first.X_RT.linear() * yaw;
      std::string ignored;
      bool ik = false;
      if (FinishPlanAtYaw(q, Yaw::kExact, frame, &turned, &ik, &ignored)) {
        *plan = std::move(turned);
        return true;
      }
    }
  }
  *why += " (and at the other " + std::to_string(n - 1) + " yaws)";
  return false;
}

bool GraspPlanner::FinishPlanAtYaw(const motion::Vector6d& q, Yaw yaw, const plants::CameraFrame& frame,
                                   GraspPlan* plan, bool* solved, std::string* why) const {
  // A pad plan is checked with its own cup on, a jaw plan with every cup (the one on is not known).
  const PickMotionPlanner& motion = plan->tool == GraspTool::kSuction ? motion_->ForPad(plan->pad) : *motion_;
  const FrameIk pre = motion.Solve(plan->tcp_frame(), plan->X_RT_pre, q, yaw == Yaw::kFree, yaw == Yaw::kHalfTurn);
  *solved = pre.ok;
  if (!pre.ok) {
    *why = "pre-grasp pose: " + pre.reason;
    return false;
  }
  // Keep the yaw the IK chose for both poses.
  const Eigen::Matrix3d turn = plan->X_RT_pre.linear().transpose() * pre.X_RF.linear();
  plan->X_RT_pre = pre.X_RF;
  plan->X_RT.linear() = plan->X_RT.linear() * turn;
  plan->q_pre = pre.q;
  plan->q_above = pre.q;
  if (config_.descent_distance > 0.0) {
    const FrameIk above = motion.Solve(plan->tcp_frame(), MovedAlongZ(pre.X_RF, -config_.descent_distance), pre.q);
    if (above.ok && (above.q - pre.q).cwiseAbs().maxCoeff() < 0.5) plan->q_above = above.q;  // same IK branch
  }
  // The end of the approach touches the part (and what it lies on): not checked for the pad; the
  // jaw's fingers go down beside the part, where the depth image showed room.
  const double unchecked = plan->tool == GraspTool::kSuction ? std::max(0.0, config_.suction_press) + 0.005 : plan->grip_depth_m;
  const JointPath approach = motion.PlanLine(plan->tcp_frame(), plan->X_RT_pre, plan->X_RT, pre.q, true, unchecked);
  if (!approach.ok) {
    *why = "approach: " + approach.reason;
    return false;
  }
  plan->approach = approach.waypoints;
  return SceneClear(*plan, q, frame, plan->tool == GraspTool::kSuction ? unchecked : 0.0, why);
}

bool GraspPlanner::SceneClear(const GraspPlan& plan, const motion::Vector6d& q, const plants::CameraFrame& frame,
                              double unchecked, std::string* why) const {
  if (!scene_) return true;
  // The fingers as the sequencer sets them: together beside a pad, open to the plan's gap for
  // the jaw.
  const double finger = plan.tool == GraspTool::kSuction ? 0.0 : 0.5 * plan.jaw_opening_m;
  Eigen::VectorXd q7(7);
  const auto check = [&](const motion::Vector6d& q6, const char* where) {
    q7 << q6, finger;
    const DepthClearanceResult hit = scene_->Check(q7, frame, plan.pad);  // the cup the sequencer mounts
    if (!hit.clear) *why = std::string(where) + ": " + hit.Describe();
    return hit.clear;
  };
  if (!check(plan.q_pre, "pre-grasp pose")) return false;
  // The move there, through q_above: the sequencer goes straight in joint space when the static
  // cell allows.
  const auto segment_clear = [&](const motion::Vector6d& a, const motion::Vector6d& b) {
    const motion::Vector6d d = b - a;
    // 0.02 rad steps: ~4 mm at the gripper for the wrist joints, ~2 cm for the base (the arm is
    // high above the parts while the base turns much).
    const int steps = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / 0.02)));
    for (int i = 1; i <= steps; ++i) {
      if (!check(a + d * (static_cast<double>(i) / steps), "move to the pre-grasp pose")) return false;
    }
    return true;
  };
  if (!segment_clear(q, plan.q_above) || !segment_clear(plan.q_above, plan.q_pre)) return false;
  // Waypoints are evenly spaced along the line: skip those within `unchecked` of its end.
  const double length = (plan.X_RT.translation() - plan.X_RT_pre.translation()).norm();
  const std::size_t n = plan.approach.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double to_end = n > 1 ? length * static_cast<double>(n - 1 - i) / static_cast<double>(n - 1) : 0.0;
    if (to_end < unchecked) break;
    if (!check(motion::Vector6d(plan.approach[i]), "approach")) return false;
  }
  return true;
}

}  // namespace tracepick::pick
