#include "tracepick/plants/parts/mass_properties.h"

#include <gtest/gtest.h>

#include "tracepick/plants/parts/part_meshes.h"
#include "tracepick/systems/framework/testing/expect_throws.h"

namespace tracepick::parts {
namespace {

TEST(MassPropertiesTest, BoxMatchesClosedForm) {
  const Eigen::Vector3d s(0.078, 0.040, 0.030);
  const double rho = 2700.0;
  const MassProperties p = ComputeMassProperties(BoxMesh(s), rho);
  const double m = rho * s.prod();
  EXPECT_NEAR(p.volume, s.prod(), 1e-15);
  EXPECT_NEAR(p.mass, m, 1e-12);
  EXPECT_LT(p.com_M.norm(), 1e-15);
  const Eigen::Vector3d expected(m / 12 * (s.y() * s.y() + s.z() * s.z()), m / 12 * (s.x() * s.x() + s.z() * s.z()),
                                 m / 12 * (s.x() * s.x() + s.y() * s.y()));
  EXPECT_LT((p.inertia_com_M.diagonal() - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT((p.inertia_com_M - Eigen::Matrix3d(p.inertia_com_M.diagonal().asDiagonal())).norm(), 1e-15);
}

TEST(MassPropertiesTest, CylinderMatchesClosedFormOfItsPolygon) {
  // A regular n-gon prism: area n/2 r^2 sin(2 pi / n); its polar moment tends to the circle's.
  const double r = 0.065, h = 0.025, rho = 7850.0;
  const int n = 256;
  const MassProperties p = ComputeMassProperties(CylinderMesh(r, h, n), rho);
  const double area = 0.5 * n * r * r * std::sin(2 * M_PI / n);
  EXPECT_NEAR(p.volume, area * h, 1e-12 * area * h);
  const double m = rho * M_PI * r * r * h;  // the circle's closed forms, within the polygon error
  EXPECT_NEAR(p.mass, m, 2e-4 * m);
  EXPECT_NEAR(p.inertia_com_M(2, 2), 0.5 * m * r * r, 5e-4 * 0.5 * m * r * r);
  const double Ixx = m / 12 * (3 * r * r + h * h);
  EXPECT_NEAR(p.inertia_com_M(0, 0), Ixx, 5e-4 * Ixx);
  EXPECT_NEAR(p.inertia_com_M(1, 1), Ixx, 5e-4 * Ixx);
}

TEST(MassPropertiesTest, SphereMatchesClosedForm) {
  const double r = 0.02;
  const MassProperties p = ComputeMassProperties(SphereMesh(r, 64, 128), 1000.0);
  const double m = 1000.0 * 4.0 / 3.0 * M_PI * r * r * r;
  EXPECT_NEAR(p.mass, m, 2e-3 * m);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p.inertia_com_M(i, i), 0.4 * m * r * r, 3e-3 * 0.4 * m * r * r);
}

TEST(MassPropertiesTest, PrincipalAxesRecoverAPosedBox) {
  const Eigen::Vector3d s(0.3, 0.2, 0.1);
  Eigen::Isometry3d X_MB = Eigen::Isometry3d::Identity();
  X_MB.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  X_MB.translation() = Eigen::Vector3d(1.0, -2.0, 0.5);
  const MassProperties p = ComputeMassProperties(BoxMesh(s).Transformed(X_MB), 1000.0);
  EXPECT_LT((p.com_M - X_MB.translation()).norm(), 1e-12);
  const PrincipalAxes axes = ComputePrincipalAxes(p);
  const double m = p.mass;
  const Eigen::Vector3d expected(m / 12 * (s.y() * s.y() + s.z() * s.z()), m / 12 * (s.x() * s.x() + s.z() * s.z()),
                                 m / 12 * (s.x() * s.x() + s.y() * s.y()));
  EXPECT_LT((axes.moments - expected).norm(), 1e-10 * expected.norm());
  // Axes closest to M's: P's axes are the box's axes themselves (a proper rotation).
  EXPECT_LT((axes.X_MP.linear() - X_MB.linear()).norm(), 1e-9);
  EXPECT_NEAR(axes.X_MP.linear().determinant(), 1.0, 1e-12);
  EXPECT_LT((axes.X_MP.translation() - X_MB.translation()).norm(), 1e-12);
}

TEST(MassPropertiesTest, SymmetricPartKeepsItsAxes) {
  // A cylinder's two equal moments leave the eigenvectors arbitrary: P must keep M's axes.
  const MassProperties p = ComputeMassProperties(CylinderMesh(0.05, 0.02, 48), 1000.0);
  const PrincipalAxes axes = ComputePrincipalAxes(p);
  EXPECT_TRUE(axes.X_MP.linear().isIdentity(0.0));
}

TEST(MassPropertiesTest, BadInput) {
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeMassProperties(BoxMesh(Eigen::Vector3d(1, 1, 1)), 0.0, "cube"),
                                  std::invalid_argument, "cube: density must be finite and > 0");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeMassProperties(BoxMesh(Eigen::Vector3d(1, 1, 1)), NAN, "cube"),
                                  std::invalid_argument, "density");
  TriangleMesh open = BoxMesh(Eigen::Vector3d(1, 1, 1));
  open.triangles.resize(open.triangles.size() - 4);  // drop the bottom cap
  TriangleMesh inverted = BoxMesh(Eigen::Vector3d(1, 1, 1));
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeMassProperties(inverted, 1.0, "inside-out"), std::invalid_argument,
                                  "inside-out: mesh volume is -1");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeMassProperties(TriangleMesh{}, 1.0, "nothing"), std::invalid_argument,
                                  "nothing: mesh has no triangles");
  TRACEPICK_EXPECT_THROWS_MESSAGE(ComputeMassProperties(open, 1.0, "lidless"), std::invalid_argument,
                                  "lidless: mesh is open (a hole of about 1.0");
}

}  // namespace
}  // namespace tracepick::parts
