#include "fem/rigid_motion.hpp"

#include <cmath>

namespace ghostfsi::fem {

Pose pose_at(const RigidMotion& m, double t) {
  switch (m.kind) {
    case MotionKind::kFixed:
      return {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, 0.0, 0.0, 0.0};
    case MotionKind::kConstantVelocity:
      return {{m.velocity[0] * t, m.velocity[1] * t},
              m.velocity,
              {0.0, 0.0},
              m.omega * t,
              m.omega,
              0.0};
    case MotionKind::kSliding:
      // The geometry stays, the surface moves: an infinite plate seen through a periodic box.
      return {{0.0, 0.0}, m.velocity, {0.0, 0.0}, 0.0, 0.0, 0.0};
    case MotionKind::kSinusoidal: {
      const double w = 2.0 * M_PI * m.frequency, s = std::sin(w * t + m.phase),
                   c = std::cos(w * t + m.phase);
      return {{m.amplitude[0] * s, m.amplitude[1] * s},
              {m.amplitude[0] * w * c, m.amplitude[1] * w * c},
              {-m.amplitude[0] * w * w * s, -m.amplitude[1] * w * w * s},
              m.angle_amplitude * s,
              m.angle_amplitude * w * c,
              -m.angle_amplitude * w * w * s};
    }
  }
  return {};
}

PointState place(const RigidMotion& m, const Pose& pose, double X, double Y) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double rx = X - m.pivot[0], ry = Y - m.pivot[1];
  const double qx = c * rx - s * ry, qy = s * rx + c * ry;  // rotated arm
  const double w = pose.theta_dot, w2 = w * w, al = pose.theta_ddot;
  // a = d'' + alpha x q - omega^2 q: the arm's tangential and centripetal parts
  return {m.pivot[0] + pose.d[0] + qx,
          m.pivot[1] + pose.d[1] + qy,
          pose.d_dot[0] - w * qy,
          pose.d_dot[1] + w * qx,
          pose.d_ddot[0] - al * qy - w2 * qx,
          pose.d_ddot[1] + al * qx - w2 * qy};
}

}  // namespace ghostfsi::fem
