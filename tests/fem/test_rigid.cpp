// Rigid bodies: prescribed motions, and a rigid-only scene pays for no internal-force pass.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/meshers.hpp"
#include "fem/structure.hpp"

namespace ghostfsi::fem {
namespace {

StructureSpec rigid_cylinder(const RigidMotion& motion) {
  StructureSpec spec;
  BodySpec b;
  b.name = "cylinder";
  b.kind = BodyKind::kRigid;
  b.mesh = ring_mesh({0.2, 0.2}, 0.04, 0.05, 32, 1);
  b.motion = motion;
  b.wetted = true;
  b.wetted_group = "outer";
  spec.bodies.push_back(std::move(b));
  return spec;
}

TEST(Rigid, RigidOnlySceneSkipsTheFemStep) {
  Structure s(rigid_cylinder({}));
  EXPECT_FALSE(s.has_deformable());
  EXPECT_TRUE(std::isinf(s.critical_dt()));
  for (int k = 0; k < 10; ++k) s.advance(1e-3, k * 1e-3);
  EXPECT_EQ(s.internal_force_passes(), 0);
  EXPECT_EQ(s.last_substeps(), 0);
  for (int i = 0; i < s.num_nodes(); ++i) EXPECT_EQ(s.x()[i], s.x0()[i]);
  EXPECT_EQ(s.segments().size(), 32u);
  for (int k = 0; k < 32; ++k) {
    const auto mid = s.segment_midpoint(k);
    const auto n = s.segment_normal(k);
    EXPECT_GT(n[0] * (mid[0] - 0.2) + n[1] * (mid[1] - 0.2), 0.0);  // out of the cylinder
    EXPECT_NEAR(s.segment_length(k), 2 * 0.05 * std::sin(M_PI / 32), 1e-15);
  }
}

TEST(Rigid, ConstantVelocityAndRotationAboutPivot) {
  RigidMotion m;
  m.kind = MotionKind::kConstantVelocity;
  m.pivot = {0.2, 0.2};
  m.velocity = {0.5, -0.1};
  m.omega = 2.0;
  Structure s(rigid_cylinder(m));
  const double t = 0.3;
  s.advance(t, 0.0);
  const double c = std::cos(2.0 * t), sn = std::sin(2.0 * t);
  for (int i = 0; i < s.num_nodes(); ++i) {
    const double rx = s.x0()[i] - 0.2, ry = s.y0()[i] - 0.2;
    EXPECT_NEAR(s.x()[i], 0.2 + 0.5 * t + c * rx - sn * ry, 1e-14);
    EXPECT_NEAR(s.y()[i], 0.2 - 0.1 * t + sn * rx + c * ry, 1e-14);
    // v = v0 + omega x r
    EXPECT_NEAR(s.vx()[i], 0.5 - 2.0 * (sn * rx + c * ry), 1e-13);
    EXPECT_NEAR(s.vy()[i], -0.1 + 2.0 * (c * rx - sn * ry), 1e-13);
  }
  const auto sv = s.segment_velocity(0, 0.5);
  const auto& sg = s.segments()[0];
  EXPECT_NEAR(sv[0], 0.5 * (s.vx()[sg.a] + s.vx()[sg.b]), 1e-15);
}

TEST(Rigid, SinusoidalOscillationVelocityIsTheTimeDerivative) {
  RigidMotion m;
  m.kind = MotionKind::kSinusoidal;
  m.pivot = {0.2, 0.2};
  m.amplitude = {0.0, 0.01};
  m.angle_amplitude = 0.1;
  m.frequency = 2.0;
  m.phase = 0.3;
  const double t = 0.37, h = 1e-6;
  Structure a(rigid_cylinder(m)), b(rigid_cylinder(m)), c(rigid_cylinder(m));
  a.advance(t - h, 0.0);
  b.advance(t, 0.0);
  c.advance(t + h, 0.0);
  for (int i = 0; i < a.num_nodes(); ++i) {
    EXPECT_NEAR(b.vx()[i], (c.x()[i] - a.x()[i]) / (2 * h), 1e-7);
    EXPECT_NEAR(b.vy()[i], (c.y()[i] - a.y()[i]) / (2 * h), 1e-7);
    // The acceleration the ghost pressure takes (tangential and centripetal parts): about
    // 0.1 (2 pi 2)^2 0.05 = 0.8 m/s^2 at the ring, so 1e-6 is six digits of it.
    EXPECT_NEAR(b.ax()[i], (c.vx()[i] - a.vx()[i]) / (2 * h), 1e-6);
    EXPECT_NEAR(b.ay()[i], (c.vy()[i] - a.vy()[i]) / (2 * h), 1e-6);
  }
  // Back at the phase-shifted start after a whole period.
  Structure d(rigid_cylinder(m));
  d.advance(0.5, 0.0);
  Structure e(rigid_cylinder(m));
  for (int i = 0; i < d.num_nodes(); ++i) EXPECT_NEAR(d.x()[i], e.x()[i], 1e-13);
}

TEST(Rigid, ExternalForceOnABodyIsTheSumOverItsNodes) {
  StructureSpec spec = rigid_cylinder({});
  Structure s(spec);
  // A uniform traction (1, 2) N/m^2 on the outer surface: resultant = traction x perimeter.
  add_segment_traction(s.segments(), 1.0, 2.0, s.x(), s.y(), s.fext_x(), s.fext_y());
  double perimeter = 0.0;
  for (int k = 0; k < static_cast<int>(s.segments().size()); ++k) perimeter += s.segment_length(k);
  const auto f = s.external_force_on(s.body_index("cylinder"));
  EXPECT_NEAR(f[0], perimeter, 1e-14);
  EXPECT_NEAR(f[1], 2.0 * perimeter, 1e-14);
}

TEST(Rigid, SegmentsBuriedInAnotherBodyAreDropped) {
  // Turek-Hron: the bar's clamped end sits inside the cylinder ring, so the arc of the ring
  // under the bar (|angle| < about 11 degrees) is no wetted surface.
  StructureSpec spec = rigid_cylinder({});
  spec.bodies[0].mesh = ring_mesh({0.2, 0.2}, 0.04, 0.05, 64, 2);
  BodySpec bar;
  bar.name = "bar";
  bar.mesh = turek_hron_bar_mesh(20, 2);
  bar.material = {MaterialModel::kSaintVenantKirchhoff, 1000.0, 1.4e6, 0.4};
  bar.clamped = bar.mesh.node_groups.at("clamped");
  bar.wetted = true;  // every boundary edge, the clamped end too
  spec.bodies.push_back(bar);
  Structure s(spec);
  int ring = 0, bar_segs = 0;
  for (int k = 0; k < static_cast<int>(s.segments().size()); ++k) {
    const auto mid = s.segment_midpoint(k);
    if (s.segments()[k].body == 0) {
      ++ring;
      EXPECT_GT(std::abs(std::atan2(mid[1] - 0.2, mid[0] - 0.2)), 10.0 * M_PI / 180);
    } else {
      ++bar_segs;
      EXPECT_GT(mid[0], kTurekHronBarX0 + 1e-6);  // the clamped end is inside the ring
    }
  }
  EXPECT_EQ(ring, 64 - 4);
  EXPECT_EQ(bar_segs, 20 + 2 + 20);
  spec.drop_buried_segments = false;
  EXPECT_EQ(Structure(spec).segments().size(), 64u + 2 * (20 + 2));
}

TEST(Rigid, DeformableClampFollowsItsBodyMotion) {
  // A bar whose clamped end translates: clamped nodes move exactly, the rest follow.
  StructureSpec spec;
  BodySpec bar;
  bar.name = "bar";
  bar.mesh = rectangle_mesh({0.0, 0.0}, 1.0, 0.1, 10, 2);
  bar.material = {MaterialModel::kSaintVenantKirchhoff, 1000.0, 1e6, 0.3};
  bar.clamped = bar.mesh.node_groups.at("left");
  bar.motion.kind = MotionKind::kConstantVelocity;
  bar.motion.velocity = {0.0, 0.1};
  spec.bodies.push_back(bar);
  Structure s(spec);
  s.advance(0.2, 0.0);
  for (int n : bar.clamped) EXPECT_NEAR(s.y()[n] - s.y0()[n], 0.02, 1e-15);
  EXPECT_GT(s.y()[s.global_node(0, 1)] - s.y0()[1], 0.0);  // dragged along next to the clamp
}

}  // namespace
}  // namespace ghostfsi::fem
