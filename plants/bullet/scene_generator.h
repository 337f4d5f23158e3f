#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/bullet/cell_world.h"
#include "tracepick/plants/parts/part_catalogue.h"

namespace tracepick::bullet {

/// A settled scene: the parts and their resting poses (what BulletPlant starts from).
struct Scene {
  std::vector<PartInstance> parts;
};

struct BinSceneOptions {
  int num_parts{10};
  /// Catalogue names to draw from, uniformly; empty = every part of the catalogue.
  std::vector<std::string> mix;
  std::uint64_t seed{1};
  /// A dropped part counts as landed when its speed stays below these for `rest_steps` steps.
  double rest_speed{0.02};           ///< m/s
  double rest_angular_speed{0.2};    ///< rad/s
  int rest_steps{30};
  double max_drop_time{1.5};         ///< s per part, then the next one drops regardless
  double final_settle_time{0.5};     ///< s after the last part (ends early once all rest)
  /// Then, restarted from rest, up to this long until every part sleeps (CellConfig's sleep
  /// speeds for 2 s, usually after ~2.5 s): the scene's parts start asleep (PartInstance::asleep),
  /// so a settled bin costs little to step until the arm reaches in. 0: no wait (parts asleep
  /// by the end of the settling still start asleep).
  double sleep_time{4.0};            ///< s
  double drop_clearance{0.02};       ///< m above the bin rim / the pile's top
};

/// Drops parts into the bin one after another, each after the previous one has landed (parts
/// dropped together fly off, DESIGN.md), from seeded random positions over the bin floor and
/// uniformly random orientations, then lets them settle. The robot stays at config.initial_q,
/// as fixed collision geometry (RobotMode::kFixedObstacle: a third less time than settling
/// beside the servoed arm, which does not move either).
/// Same seed, options, config and catalogue => bit-identical poses (on any thread: each call
/// builds its own world). Part ids are 1..num_parts in drop order.
/// Throws std::invalid_argument when a part type cannot fit in the bin (its bounding sphere's
/// diameter exceeds the inner width or length), naming the part and the sizes; for num_parts < 0
/// or an unknown name in `mix` (std::out_of_range from the catalogue).
Scene GenerateBinScene(const parts::PartCatalogue& catalogue, const BinSceneOptions& options,
                       const CellConfig& config = {});

/// One part resting on the table at (x, y) in R, dropped from just above it with a seeded random
/// orientation (or flat, with P's axes along R's, when `random_orientation` is false), settled.
Scene GenerateTableScene(const parts::PartType& type, const Eigen::Vector2d& xy, std::uint64_t seed,
                         bool random_orientation = true, const CellConfig& config = {});

/// Positions of every part of a scene after settling, as poses (convenience for tests).
std::vector<Eigen::Isometry3d> ScenePoses(const Scene& scene);

}  // namespace tracepick::bullet
