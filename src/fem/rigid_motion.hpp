// Prescribed rigid-body motion: a translation d(t) of the pivot and a rotation theta(t) about
// it, x(t) = p + d(t) + R(theta(t)) (X - p). Walls and the cylinder are rigid FEM elements.
#pragma once

#include <array>

namespace ghostfsi::fem {

enum class MotionKind {
  kFixed,             // x = X
  kConstantVelocity,  // d = v t, theta = omega t
  kSinusoidal,        // d = A sin(2 pi f t + phase), theta = Theta sin(2 pi f t + phase)
  kSliding,           // x = X, v = velocity: the surface of an endless belt or plate
};

struct RigidMotion {
  MotionKind kind = MotionKind::kFixed;
  std::array<double, 2> pivot{0.0, 0.0};
  std::array<double, 2> velocity{0.0, 0.0};   // constant velocity (m/s)
  double omega = 0.0;                         // constant angular velocity (rad/s)
  std::array<double, 2> amplitude{0.0, 0.0};  // sinusoidal translation amplitude (m)
  double angle_amplitude = 0.0;               // sinusoidal rotation amplitude (rad)
  double frequency = 0.0;                     // Hz
  double phase = 0.0;                         // rad
};

struct Pose {
  std::array<double, 2> d, d_dot, d_ddot;  // pivot translation and its first two rates
  double theta, theta_dot, theta_ddot;
};

[[nodiscard]] Pose pose_at(const RigidMotion& m, double t);

// Position, velocity and acceleration at time t of the material point (X, Y).
struct PointState {
  double x, y, vx, vy, ax, ay;
};
[[nodiscard]] PointState place(const RigidMotion& m, const Pose& pose, double X, double Y);

}  // namespace ghostfsi::fem
