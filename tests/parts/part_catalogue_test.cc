#include "tracepick/plants/parts/part_catalogue.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "tracepick/common/mesh_io.h"
#include "tracepick/plants/parts/mass_properties.h"
#include "tracepick/plants/parts/part_builder.h"
#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/systems/framework/testing/expect_throws.h"
#include "scratch_dir.h"

namespace tracepick::parts {
namespace {

using testing::ScratchDir;
using testing::WriteText;

TEST(PartCatalogueTest, DefaultCatalogueHoldsTheFiveThesisParts) {
  const PartCatalogue catalogue = PartCatalogue::LoadDefault();
  EXPECT_EQ(catalogue.names(),
            (std::vector<std::string>{"baseplate", "gearwheel", "housing", "motor", "support_gearwheel"}));
  EXPECT_TRUE(std::filesystem::path(DefaultPartCatalogueFile()).is_absolute());
  // Plausible masses for the stated materials (kg).
  struct Range {
    const char* name;
    double lo, hi;
  };
  for (const Range& r : {Range{"housing", 0.06, 0.15}, Range{"gearwheel", 0.28, 0.38},  // PA6
                         Range{"support_gearwheel", 0.03, 0.07}, Range{"baseplate", 0.3, 0.4},
                         Range{"motor", 0.199, 0.201}}) {
    SCOPED_TRACE(r.name);
    const PartType& part = catalogue.Get(r.name);
    EXPECT_GT(part.mass, r.lo);
    EXPECT_LT(part.mass, r.hi);
    // P is the principal frame: the mesh's centroid is the origin and its inertia is diagonal.
    const MassProperties p = ComputeMassProperties(part.visual_mesh, part.mass / part.visual_mesh.Volume());
    EXPECT_LT(p.com_M.norm(), 1e-9);
    EXPECT_LT((p.inertia_com_M - Eigen::Matrix3d(part.principal_inertia.asDiagonal())).norm(),
              1e-9 * part.principal_inertia.norm());
    EXPECT_FALSE(part.collision.empty());
    EXPECT_GT(part.friction, 0.2);
  }
}

TEST(PartCatalogueTest, PartFramesAndCollisionShapes) {
  const PartCatalogue catalogue = PartCatalogue::LoadDefault();
  // The housing is open at the bottom: its COM lies above the centre of its bounds. Its collision
  // shape is an open box like the mesh: five boxes that together cover exactly the mesh bounds,
  // leaving the cavity (24 mm deep from the open side) empty.
  const PartType& housing = catalogue.Get("housing");
  const Eigen::AlignedBox3d bounds = housing.visual_mesh.Bounds();
  EXPECT_LT(bounds.center().z(), -0.002);
  ASSERT_EQ(housing.collision.size(), 5u);
  Eigen::AlignedBox3d covered;
  const Eigen::Vector3d cavity_center = bounds.center() - Eigen::Vector3d(0, 0, 0.003);
  for (const CollisionPrimitive& box : housing.collision) {
    EXPECT_EQ(box.kind, CollisionPrimitive::Kind::kBox);
    covered.extend(box.X_PG * Eigen::Vector3d(box.size / 2.0));
    covered.extend(box.X_PG * Eigen::Vector3d(-box.size / 2.0));
    const Eigen::Vector3d c = box.X_PG.inverse() * cavity_center;
    EXPECT_FALSE((c.cwiseAbs().array() < (box.size / 2.0).array()).all()) << "a box fills the cavity";
  }
  EXPECT_LT((covered.min() - bounds.min()).norm(), 1e-9);
  EXPECT_LT((covered.max() - bounds.max()).norm(), 1e-9);
  // Gearwheel: one tip cylinder along P's z (bore ignored for physics).
  const PartType& gear = catalogue.Get("gearwheel");
  ASSERT_EQ(gear.collision.size(), 1u);
  EXPECT_EQ(gear.collision[0].kind, CollisionPrimitive::Kind::kCylinder);
  EXPECT_NEAR(gear.collision[0].size.x(), 0.065, 1e-12);
  EXPECT_GT(gear.principal_inertia.z(), gear.principal_inertia.x());  // a disc spins hardest about its axis
  // Baseplate: a convex hull of its mesh, the curved edge reaching x = max.
  const PartType& plate = catalogue.Get("baseplate");
  ASSERT_EQ(plate.collision.size(), 1u);
  EXPECT_EQ(plate.collision[0].kind, CollisionPrimitive::Kind::kConvexHull);
  EXPECT_GE(plate.collision[0].hull_points.size(), 50u);
  // The motor: three primitives, the whole stack 45 mm along z.
  EXPECT_EQ(catalogue.Get("motor").collision.size(), 3u);
}

// Bounds of a collision primitive in P (cylinders by their bounding box).
Eigen::AlignedBox3d PrimitiveBounds(const CollisionPrimitive& g) {
  Eigen::AlignedBox3d box;
  if (g.kind == CollisionPrimitive::Kind::kConvexHull) {
    for (const auto& p : g.hull_points) box.extend(g.X_PG * p);
    return box;
  }
  const Eigen::Vector3d half = g.kind == CollisionPrimitive::Kind::kBox ? Eigen::Vector3d(0.5 * g.size)
                               : g.kind == CollisionPrimitive::Kind::kCylinder
                                   ? Eigen::Vector3d(g.size.x(), g.size.x(), 0.5 * g.size.z())
                                   : Eigen::Vector3d(g.size);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
    box.extend(g.X_PG * s.cwiseProduct(half));
  }
  return box;
}

TEST(PartCatalogueTest, CollisionShapesCoverTheVisualMeshes) {
  // The physics shape must sit where the visual mesh is (same frame, right offsets): their bounds
  // agree within 0.5 mm (the gear's tip cylinder is round where the teeth are not).
  const PartCatalogue catalogue = PartCatalogue::LoadDefault();
  for (const std::string& name : catalogue.names()) {
    SCOPED_TRACE(name);
    const PartType& part = catalogue.Get(name);
    Eigen::AlignedBox3d collision;
    for (const auto& g : part.collision) collision.extend(PrimitiveBounds(g));
    const Eigen::AlignedBox3d visual = part.visual_mesh.Bounds();
    EXPECT_LT((collision.min() - visual.min()).cwiseAbs().maxCoeff(), 0.0005);
    EXPECT_LT((collision.max() - visual.max()).cwiseAbs().maxCoeff(), 0.0005);
  }
  // The motor's three shapes stack along z without gaps: body, flange, shaft.
  const auto& motor = catalogue.Get("motor").collision;
  ASSERT_EQ(motor.size(), 3u);
  EXPECT_NEAR(PrimitiveBounds(motor[0]).max().z(), PrimitiveBounds(motor[1]).min().z(), 1e-12);
  EXPECT_NEAR(PrimitiveBounds(motor[1]).max().z(), PrimitiveBounds(motor[2]).min().z(), 1e-12);
}

TEST(PartCatalogueTest, GetAndAddErrors) {
  PartCatalogue catalogue = PartCatalogue::LoadDefault();
  TRACEPICK_EXPECT_THROWS_MESSAGE(catalogue.Get("sprocket"), std::out_of_range,
                                  "no part 'sprocket' (known: baseplate, gearwheel, housing, motor, support_gearwheel)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(catalogue.Add(catalogue.Get("motor")), std::invalid_argument,
                                  "already has a part 'motor'");
  PartType broken = catalogue.Get("motor");
  broken.name = "broken";
  broken.mass = -1.0;
  TRACEPICK_EXPECT_THROWS_MESSAGE(catalogue.Add(broken), std::invalid_argument, "part 'broken': mass");
}

class CatalogueFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = ScratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    // A user's CAD part: a 100 x 60 x 20 mm block exported in mm, rotated and off-centre in its
    // CAD frame.
    Eigen::Isometry3d X_CAD = Eigen::Isometry3d::Identity();
    X_CAD.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    X_CAD.translation() = Eigen::Vector3d(250, -40, 12);
    WriteObj(BoxMesh(Eigen::Vector3d(100, 60, 20)).Transformed(X_CAD), (dir_ / "block.obj").string());
    WriteStlBinary(BoxMesh(Eigen::Vector3d(10, 10, 10)), (dir_ / "cube.stl").string());
    TriangleMesh open = BoxMesh(Eigen::Vector3d(10, 10, 10));
    open.triangles.pop_back();
    WriteObj(open, (dir_ / "open.obj").string());
    TriangleMesh inverted = BoxMesh(Eigen::Vector3d(10, 10, 10));
    for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
    WriteObj(inverted, (dir_ / "inverted.obj").string());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Writes a catalogue with one entry (`body` = its fields after the name) and loads it.
  PartCatalogue Load(const std::string& body) {
    WriteText(dir_ / "c.yaml", "parts:\n  - name: widget\n" + body);
    return PartCatalogue::LoadFile((dir_ / "c.yaml").string());
  }
  std::string File() const { return (dir_ / "c.yaml").string(); }
  std::filesystem::path dir_;
};

TEST_F(CatalogueFileTest, UserCadPartGoesIntoItsPrincipalFrame) {
  const PartCatalogue c = Load(
      "    mesh: block.obj\n    scale: 0.001\n    density: 1000\n    friction: 0.6\n    restitution: 0.2\n"
      "    color: [10, 20, 30]\n");
  const PartType& p = c.Get("widget");
  EXPECT_NEAR(p.mass, 0.12, 1e-12);
  const double m = 0.12, a = 0.1, b = 0.06, h = 0.02;
  const Eigen::Vector3d expected(m / 12 * (b * b + h * h), m / 12 * (a * a + h * h), m / 12 * (a * a + b * b));
  EXPECT_LT((p.principal_inertia - expected).norm(), 1e-9 * expected.norm());
  // In P the block is axis-aligned and centred again.
  EXPECT_LT((p.visual_mesh.Bounds().sizes() - Eigen::Vector3d(a, b, h)).norm(), 1e-9);
  EXPECT_LT(p.visual_mesh.Bounds().center().norm(), 1e-9);
  EXPECT_EQ(p.color, (perception::Rgb{10, 20, 30}));
  EXPECT_DOUBLE_EQ(p.friction, 0.6);
  ASSERT_EQ(p.collision.size(), 1u);  // default: the convex hull
  EXPECT_EQ(p.collision[0].kind, CollisionPrimitive::Kind::kConvexHull);
  EXPECT_EQ(p.collision[0].hull_points.size(), 8u + 2u);  // corners + the two fan centres
}

TEST_F(CatalogueFileTest, PrimitivePartsAndCollisionOverrides) {
  const PartCatalogue c = Load(
      "    primitive: {shape: cylinder, radius: 0.02, length: 0.1}\n    mass: 0.5\n"
      "  - name: ball\n    primitive: {shape: sphere, radius: 1}\n    scale: 0.01\n    density: 7850\n"
      "  - name: brick\n    primitive: {shape: box, size: [1, 2, 3]}\n    scale: [0.1, 0.01, 0.01]\n    density: 1000\n"
      "    collision:\n      - {shape: sphere, radius: 0.01, xyz: [0.05, 0, 0]}\n"
      "      - {shape: box, size: [0.1, 0.02, 0.03], rpy: [0, 0, 0]}\n");
  const PartType& cyl = c.Get("widget");
  EXPECT_DOUBLE_EQ(cyl.mass, 0.5);
  ASSERT_EQ(cyl.collision.size(), 1u);
  EXPECT_EQ(cyl.collision[0].kind, CollisionPrimitive::Kind::kCylinder);
  EXPECT_EQ(cyl.collision[0].size, Eigen::Vector3d(0.02, 0.02, 0.1));
  const PartType& ball = c.Get("ball");
  EXPECT_NEAR(ball.mass, 7850 * 4.0 / 3.0 * M_PI * 1e-6, 0.01 * ball.mass);  // tessellated: ~0.7% low
  EXPECT_EQ(ball.collision[0].size, Eigen::Vector3d::Constant(0.01));
  const PartType& brick = c.Get("brick");
  EXPECT_NEAR(brick.mass, 1000 * 0.1 * 0.02 * 0.03, 1e-12);
  ASSERT_EQ(brick.collision.size(), 2u);
  EXPECT_LT((brick.collision[0].X_PG.translation() - Eigen::Vector3d(0.05, 0, 0)).norm(), 1e-12);
}

TEST_F(CatalogueFileTest, ErrorsNameFileEntryAndField) {
  const std::string f = (dir_ / "c.yaml").string();
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: missing.stl\n    density: 1000\n"), std::runtime_error,
                                  "part 'widget' (entry 0): field 'mesh': file '");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: missing.stl\n    density: 1000\n"), std::runtime_error,
                                  "missing.stl' does not exist");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1000\n    mass: 1\n"), std::runtime_error,
                                  f + ":5: part 'widget' (entry 0): field 'mass': give either 'mass' or 'density'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n"), std::runtime_error,
                                  "field 'density': give 'density' (kg/m^3) or 'mass' (kg)");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    mass: 0\n"), std::runtime_error,
                                  "field 'mass': must be > 0, got 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: -7850\n"), std::runtime_error,
                                  "field 'density': must be > 0, got -7850");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1000\n    scale: 0\n"), std::runtime_error,
                                  "field 'scale': must be > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1000\n    scale: [1, -1, 1]\n"),
                                  std::runtime_error, "field 'scale': every factor must be > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1000\n    frction: 0.3\n"),
                                  std::runtime_error, "field 'frction': unknown key (allowed: collision, color");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: open.obj\n    density: 1000\n"), std::runtime_error,
                                  "part 'widget' (entry 0): field 'mesh': '");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: open.obj\n    density: 1000\n"), std::runtime_error,
                                  "open.obj': mesh is open");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: inverted.obj\n    density: 1000\n"), std::runtime_error,
                                  "inverted.obj': mesh volume is -");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    primitive: {shape: box, size: [1, 1, 1]}\n"
                                       "    density: 1\n"),
                                  std::runtime_error, "give exactly one of 'mesh'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    primitive: {shape: cone, radius: 1}\n    density: 1\n"),
                                  std::runtime_error, "field 'primitive.shape': unknown shape 'cone'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    primitive: {shape: cylinder, radius: 1}\n    density: 1\n"),
                                  std::runtime_error, "a cylinder needs 'length'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    primitive: {shape: sphere, radius: 1}\n    scale: [1, 2, 1]\n"
                                       "    density: 1\n"),
                                  std::runtime_error, "needs a uniform scale");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1\n    collision: hull\n"),
                                  std::runtime_error, "field 'collision': must be 'convex_hull' or a list");
  TRACEPICK_EXPECT_THROWS_MESSAGE(
      Load("    mesh: cube.stl\n    density: 1\n    collision:\n      - {shape: box, size: [1, 1, 1], xzy: [0, 0, 0]}\n"),
      std::runtime_error, "field 'collision[0].xzy': unknown key");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1\n    restitution: 2\n"), std::runtime_error,
                                  "field 'restitution': must be in [0, 1]");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1\n    color: [300, 0, 0]\n"),
                                  std::runtime_error, "field 'color': components must be integers 0-255");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: heavy\n"), std::runtime_error,
                                  "field 'density': must be a number, got 'heavy'");
  TRACEPICK_EXPECT_THROWS_MESSAGE(Load("    mesh: cube.stl\n    density: 1\n  - name: widget\n    mesh: cube.stl\n"
                                       "    density: 1\n"),
                                  std::runtime_error, "part 'widget' (entry 1): field 'name': duplicate part name");
}

TEST_F(CatalogueFileTest, FileLevelErrors) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(PartCatalogue::LoadFile((dir_ / "none.yaml").string()), std::runtime_error,
                                  "none.yaml: part catalogue file does not exist");
  WriteText(dir_ / "bad.yaml", "parts:\n  - name: [unclosed\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PartCatalogue::LoadFile((dir_ / "bad.yaml").string()), std::runtime_error,
                                  "bad.yaml:3: malformed YAML");
  WriteText(dir_ / "top.yaml", "part:\n  - name: x\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PartCatalogue::LoadFile((dir_ / "top.yaml").string()), std::runtime_error,
                                  "field 'part': unknown key (allowed: parts)");
  WriteText(dir_ / "empty.yaml", "parts: []\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PartCatalogue::LoadFile((dir_ / "empty.yaml").string()), std::runtime_error,
                                  "field 'parts': must be a non-empty list");
  WriteText(dir_ / "noname.yaml", "parts:\n  - mesh: cube.stl\n");
  TRACEPICK_EXPECT_THROWS_MESSAGE(PartCatalogue::LoadFile((dir_ / "noname.yaml").string()), std::runtime_error,
                                  "entry 0: field 'name': missing or empty");
}

TEST(PartBuilderTest, BuildErrorsNameThePart) {
  PartSpec spec;
  spec.name = "lump";
  spec.mesh_M = BoxMesh(Eigen::Vector3d(1, 1, 1));
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildPartType(spec), std::invalid_argument, "part 'lump': give exactly one");
  spec.mass = NAN;
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildPartType(spec), std::invalid_argument, "part 'lump': mass must be finite");
  spec.mass = 2.0;
  spec.friction = -0.1;
  TRACEPICK_EXPECT_THROWS_MESSAGE(BuildPartType(spec), std::invalid_argument, "part 'lump': friction");
  spec.friction = 0.5;
  EXPECT_NEAR(BuildPartType(spec).principal_inertia.x(), 2.0 / 6.0, 1e-12);
}

}  // namespace
}  // namespace tracepick::parts
