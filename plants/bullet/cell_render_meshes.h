#pragma once

#include <cstdint>

#include "tracepick/common/triangle_mesh.h"
#include "tracepick/plants/bullet/cell_config.h"
#include "tracepick/plants/rendering/render_scene.h"
#include "tracepick/systems/motion/kinematics/robot_link.h"

/// The cell's geometry as render meshes, shared by the Bullet plant's camera and the synthetic
/// dataset generator, so both draw the same table, bin and robot with the same labels.
namespace tracepick::bullet {

/// Labels of the cell geometry in rendered label images (parts carry their id >= 1).
inline constexpr std::int32_t kRobotRenderLabel = -1;
inline constexpr std::int32_t kTableRenderLabel = -2;
inline constexpr std::int32_t kBinRenderLabel = -3;

/// The bin's floor and four walls in its frame B (origin at the centre of the inner floor).
TriangleMesh BinMesh(const BinConfig& bin);
/// The table box in its own frame (centred; the caller poses it with its top at z = 0).
rendering::RenderMesh TableRenderMesh(const TableConfig& table);
rendering::RenderMesh BinRenderMesh(const BinConfig& bin);
/// A robot link's visuals (or its collisions when it has no visual) as one mesh in the link
/// frame; empty when the link has no geometry.
rendering::RenderMesh LinkRenderMesh(const motion::RobotLink& link);

}  // namespace tracepick::bullet
