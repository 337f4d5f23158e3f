#include "tracepick/systems/motion/planning/collision_free_path.h"

#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace tracepick::motion {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Uniform sampling from our own seeded engine. OMPL's RNGs draw their seeds from one process-wide
// sequence, so a plan would depend on how many planners ran before it; ours depends on the seed only.
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), engine_(seed) {}

  void sampleUniform(ob::State* state) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const auto& bounds = space->getBounds();
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned i = 0; i < space->getDimension(); ++i) {
      values[i] = std::uniform_real_distribution<double>(bounds.low[i], bounds.high[i])(engine_);
    }
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const auto& bounds = space->getBounds();
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* centre = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned i = 0; i < space->getDimension(); ++i) {
      const double lo = std::max(bounds.low[i], centre[i] - distance);
      const double hi = std::min(bounds.high[i], centre[i] + distance);
      values[i] = std::uniform_real_distribution<double>(lo, hi)(engine_);
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const auto& bounds = space->getBounds();
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* centre = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned i = 0; i < space->getDimension(); ++i) {
      const double v = centre[i] + stddev * std::normal_distribution<double>(0.0, 1.0)(engine_);
      values[i] = std::clamp(v, bounds.low[i], bounds.high[i]);
    }
  }

 private:
  std::mt19937_64 engine_;
};

// Converts between OMPL states (the planned joints) and full checker configurations.
class ConfigurationMap {
 public:
  ConfigurationMap(int planned, Eigen::VectorXd template_q) : planned_(planned), q_(std::move(template_q)) {}

  const Eigen::VectorXd& ToConfiguration(const ob::State* state) {
    const double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < planned_; ++i) q_[i] = values[i];
    return q_;
  }
  Eigen::VectorXd Copy(const ob::State* state) { return ToConfiguration(state); }
  void ToState(const Eigen::VectorXd& q, ob::State* state) const {
    double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < planned_; ++i) values[i] = q[i];
  }

 private:
  int planned_;
  Eigen::VectorXd q_;
};

// Edges are valid when the checker's dense path check finds them free: no geometry moves more
// than max_step between checks, whatever OMPL's own state-space resolution would say.
class CheckerMotionValidator final : public ob::MotionValidator {
 public:
  CheckerMotionValidator(const ob::SpaceInformationPtr& si, CollisionChecker* checker, ConfigurationMap* map,
                         double max_step)
      : ob::MotionValidator(si), checker_(checker), map_(map), max_step_(max_step) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const Eigen::VectorXd qa = map_->Copy(a);
    const bool free = !checker_->CheckPath(qa, map_->ToConfiguration(b), max_step_).in_collision;
    if (free) ++valid_; else ++invalid_;
    return free;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::VectorXd qa = map_->Copy(a);
    const Eigen::VectorXd qb = map_->Copy(b);
    const PathCheckResult check = checker_->CheckPath(qa, qb, max_step_);
    if (!check.in_collision) {
      ++valid_;
      return true;
    }
    ++invalid_;
    // The last sample before the collision, conservatively one check step back.
    const double fraction = check.num_steps > 0 ? std::max(0.0, check.fraction - 1.0 / check.num_steps) : 0.0;
    last_valid.second = fraction;
    if (last_valid.first != nullptr) map_->ToState(qa + fraction * (qb - qa), last_valid.first);
    return false;
  }

 private:
  CollisionChecker* checker_;
  ConfigurationMap* map_;
  double max_step_;
};

void CheckOptions(const CollisionFreePathOptions& o) {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::logic_error(std::string("PlanCollisionFreePath: options.") + name + " = " + std::to_string(v) +
                             " must be positive and finite");
    }
  };
  positive(o.max_check_step, "max_check_step");
  positive(o.planner_range, "planner_range");
  if (o.max_planner_iterations < 1) throw std::logic_error("PlanCollisionFreePath: options.max_planner_iterations must be >= 1");
  if (o.shortcut_attempts < 0) throw std::logic_error("PlanCollisionFreePath: options.shortcut_attempts must be >= 0");
}

void CheckInputs(CollisionChecker* checker, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                 const Eigen::Ref<const Eigen::VectorXd>& q_goal, const JointLimits& limits) {
  if (checker == nullptr) throw std::logic_error("PlanCollisionFreePath: checker is null");
  const int n = checker->num_positions();
  for (const auto& [q, name] : {std::pair{&q_start, "q_start"}, std::pair{&q_goal, "q_goal"}}) {
    if (q->size() != n) {
      throw std::logic_error(std::string("PlanCollisionFreePath: ") + name + " has " + std::to_string(q->size()) +
                             " entries but the collision checker has " + std::to_string(n) + " positions");
    }
    if (!q->allFinite()) throw std::logic_error(std::string("PlanCollisionFreePath: ") + name + " is not finite");
  }
  if (limits.size() < 1 || limits.size() > n) {
    throw std::logic_error("PlanCollisionFreePath: the limits have " + std::to_string(limits.size()) +
                           " joints; the checker has " + std::to_string(n) + " positions");
  }
  for (int i = limits.size(); i < n; ++i) {
    if (q_start[i] != q_goal[i]) {
      throw std::logic_error("PlanCollisionFreePath: position " + std::to_string(i) +
                             " is not planned (beyond the limits' joints) but differs between q_start (" +
                             std::to_string(q_start[i]) + ") and q_goal (" + std::to_string(q_goal[i]) + ")");
    }
  }
}

std::string DescribeCollision(const CollisionResult& collision) { return collision.ToString(); }

// Random shortcuts: join two waypoints directly whenever that segment is free. Seeded.
void Shortcut(CollisionChecker* checker, double max_step, int attempts, std::uint64_t seed,
              std::vector<Eigen::VectorXd>* path) {
  std::mt19937_64 engine(seed ^ 0x9E3779B97F4A7C15ULL);
  for (int k = 0; k < attempts && path->size() > 2; ++k) {
    const int n = static_cast<int>(path->size());
    int i = std::uniform_int_distribution<int>(0, n - 1)(engine);
    int j = std::uniform_int_distribution<int>(0, n - 1)(engine);
    if (i > j) std::swap(i, j);
    if (j - i < 2) continue;
    if (!checker->CheckPath((*path)[i], (*path)[j], max_step).in_collision) {
      path->erase(path->begin() + i + 1, path->begin() + j);
    }
  }
}

}  // namespace

CollisionFreePathResult PlanCollisionFreePath(CollisionChecker* checker, const Eigen::Ref<const Eigen::VectorXd>& q_start,
                                              const Eigen::Ref<const Eigen::VectorXd>& q_goal, const JointLimits& limits,
                                              const CollisionFreePathOptions& options) {
  CheckOptions(options);
  CheckInputs(checker, q_start, q_goal, limits);
  const int planned = limits.size();
  CollisionFreePathResult result;

  for (const auto& [q, name] : {std::pair{&q_start, "start"}, std::pair{&q_goal, "goal"}}) {
    if (const auto violation = limits.FindViolation(q->head(planned))) {
      result.reason = std::string("the ") + name + " is outside the joint limits: " + violation->ToString();
      return result;
    }
    CollisionResult collision = checker->CheckConfiguration(*q);
    if (collision.in_collision) {
      result.reason = std::string("the ") + name + " is in collision: " + DescribeCollision(collision);
      result.straight_check.in_collision = true;
      result.straight_check.q = *q;
      result.straight_check.collision = std::move(collision);
      return result;
    }
  }

  if (options.try_straight_first) {
    result.straight_check = checker->CheckPath(q_start, q_goal, options.max_check_step);
    if (!result.straight_check.in_collision) {
      result.ok = true;
      result.reason = "straight path is free";
      result.waypoints = {q_start, q_goal};
      return result;
    }
  }

  // OMPL prints progress at INFO level to stdout; keep it to warnings and errors.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto space = std::make_shared<ob::RealVectorStateSpace>(planned);
  ob::RealVectorBounds bounds(planned);
  for (int i = 0; i < planned; ++i) {
    bounds.setLow(i, limits.lower()[i]);
    bounds.setHigh(i, limits.upper()[i]);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  ConfigurationMap validity_map(planned, q_start);
  ConfigurationMap motion_map(planned, q_start);
  si->setStateValidityChecker([&](const ob::State* state) {
    return si->satisfiesBounds(state) && !checker->IsInCollision(validity_map.ToConfiguration(state));
  });
  si->setMotionValidator(std::make_shared<CheckerMotionValidator>(si, checker, &motion_map, options.max_check_step));
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  validity_map.ToState(q_start, start.get());
  validity_map.ToState(q_goal, goal.get());
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(start, goal);

  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(options.planner_range);
  planner->setProblemDefinition(problem);
  // Linear nearest-neighbour search is exact and has no randomness of its own (GNAT has).
  // setNearestNeighbors also runs the planner's setup (a second setup() only warns).
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();

  int iterations = 0;
  const int budget = options.max_planner_iterations;
  const ob::PlannerStatus status =
      planner->solve(ob::PlannerTerminationCondition([&iterations, budget] { return ++iterations > budget; }));
  result.used_planner = true;
  result.planner_iterations = std::min(iterations, budget);

  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.reason = "the straight path collides (" + DescribeCollision(result.straight_check.collision) +
                    ") and RRTConnect found no path in " + std::to_string(budget) + " iterations";
    return result;
  }
  const auto* path = problem->getSolutionPath()->as<og::PathGeometric>();
  ConfigurationMap out_map(planned, q_start);
  std::vector<Eigen::VectorXd> waypoints;
  for (std::size_t i = 0; i < path->getStateCount(); ++i) waypoints.push_back(out_map.Copy(path->getState(i)));
  // The endpoints exactly as given (OMPL copies them, but keep bit-exactness explicit).
  waypoints.front() = q_start;
  waypoints.back() = q_goal;
  result.raw_waypoints = static_cast<int>(waypoints.size());
  Shortcut(checker, options.max_check_step, options.shortcut_attempts, options.seed, &waypoints);
  result.waypoints = std::move(waypoints);
  result.ok = true;
  result.reason = "planned around an obstacle with RRTConnect";
  return result;
}

}  // namespace tracepick::motion
