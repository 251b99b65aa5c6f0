#include "boundary/open_boundary.hpp"

#include <algorithm>
#include <cmath>

#include "ghostfsi/kernels/wcsph.hpp"

namespace ghostfsi::boundary {

using sph::Zone;

double inflow_velocity(const InletSpec& in, double y, double t) {
  double u = in.mean_velocity;
  if (in.profile == InletProfile::parabolic) {
    const double H = in.y_max - in.y_min, s = y - in.y_min;
    u *= 1.5 * 4.0 * s * (H - s) / (H * H);  // (35): peak 1.5 U-bar at mid-height
  }
  if (t < in.ramp_time) u *= 0.5 * (1.0 - std::cos(M_PI * t / in.ramp_time));  // (36)
  return u;
}

namespace {
bool in_opening(double y, double y_min, double y_max) {
  return y >= y_min && y <= y_max;
}
}  // namespace

Zone buffer_zone_at(const Case& c, double x, double y) {
  const double dx = c.fluid.dx;
  if (const auto& in = c.inlet) {
    if (x < in->x && x >= in->x - in->layers * dx && in_opening(y, in->y_min, in->y_max))
      return Zone::inlet;
  }
  if (const auto& out = c.outlet) {
    if (x >= out->x && x < out->x + out->layers * dx && in_opening(y, out->y_min, out->y_max))
      return Zone::outlet;
  }
  return Zone::fluid;
}

OpenBoundaries::OpenBoundaries(const Case& c, const sph::FluidModel& model)
    : inlet_(c.inlet), outlet_(c.outlet), dx_(c.fluid.dx), flux_t_from_(c.flux_t_from) {
  if (outlet_) {
    rho_out_ = kernels::density_from_pressure(outlet_->pressure, model.rho0, model.c2, model.p0);
  }
}

void OpenBoundaries::initialise(sph::FluidState& s) {
  counters_ = {};
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.zone[i] == Zone::inlet) {
      s.vx[i] = inflow_velocity(*inlet_, s.y[i], 0.0);
      s.vy[i] = 0.0;
    } else if (s.zone[i] == Zone::outlet) {
      s.rho[i] = rho_out_;
    }
  }
  std::int64_t id = 0;
  for (const auto v : s.id) id = std::max(id, v + 1);
  counters_.next_id = id;
}

void OpenBoundaries::impose_rates(sph::FluidState& s) const {
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Zone z = s.zone[i];
    if (z == Zone::fluid) continue;
    s.shift_x[i] = 0.0;
    s.shift_y[i] = 0.0;
    if (z == Zone::inlet) {
      s.ax[i] = 0.0;  // its density follows (6)
      s.ay[i] = 0.0;
    } else {
      s.drho[i] = 0.0;  // its velocity follows (7)
    }
  }
}

void OpenBoundaries::spawn_inlet_particle(sph::FluidState& s, std::size_t parent, double t) {
  const std::size_t k = s.push_copy(parent);
  s.x[k] -= inlet_->layers * dx_;  // one buffer length upstream, on the parent's row
  s.vx[k] = inflow_velocity(*inlet_, s.y[k], t);
  s.vy[k] = 0.0;
  s.zone[k] = Zone::inlet;
  s.id[k] = counters_.next_id++;
  for (auto* a : {&s.ax, &s.ay, &s.shift_x, &s.shift_y}) (*a)[k] = 0.0;
}

void OpenBoundaries::update(sph::FluidState& s, double t, double dt) {
  const std::size_t n = s.size();
  const bool count = t >= flux_t_from_;
  crossed_inlet_.clear();
  removed_.assign(n, 0);
  bool any_removed = false;
  const double in_x = inlet_ ? inlet_->x : 0.0, in_end = inlet_ ? in_x - inlet_->layers * dx_ : 0.0;
  const double out_x = outlet_ ? outlet_->x : 0.0;
  const double out_end = outlet_ ? out_x + outlet_->layers * dx_ : 0.0;
  const double w_in = inlet_ ? inlet_->layers * dx_ : 0.0;
  const double w_out = outlet_ ? outlet_->layers * dx_ : 0.0;
  double slab_in = 0.0, slab_out = 0.0;  // sum m vx over each slab
  for (std::size_t i = 0; i < n; ++i) {
    const double x = s.x[i];
    Zone z = s.zone[i];
    if (z == Zone::fluid) {
      if (inlet_ && x >= in_x && x < in_x + w_in) slab_in += s.m[i] * s.vx[i];
      if (outlet_ && x < out_x && x >= out_x - w_out) slab_out += s.m[i] * s.vx[i];
    }
    if (inlet_) {
      if (z == Zone::inlet) {
        if (x >= in_x) {
          z = Zone::fluid;
          crossed_inlet_.push_back(i);
          if (count) counters_.mass_in += s.m[i];
        } else {
          s.vx[i] = inflow_velocity(*inlet_, s.y[i], t);
          s.vy[i] = 0.0;
        }
      } else if (x < in_end) {
        removed_[i] = 1;  // backflow out through the inlet buffer
        any_removed = true;
        counters_.mass_lost += s.m[i];
        continue;
      }
    }
    if (outlet_) {
      const bool in_y = in_opening(s.y[i], outlet_->y_min, outlet_->y_max);
      if (z == Zone::fluid && x >= out_x && in_y) {
        z = Zone::outlet;
        if (count) counters_.mass_out += s.m[i];
      } else if (z == Zone::outlet && x < out_x) {
        z = Zone::fluid;  // back upstream: the plane is crossed the other way
        if (count) counters_.mass_out -= s.m[i];
      }
      // Past the buffer, whatever its zone: a particle that reached it outside the opening
      // (sliding along a wall's face) has left the domain all the same. So has a buffer
      // particle out through the opening's sides: its pressure is the outlet's, so a wall
      // beside the buffer pushes it back no harder than p_out does, and at p = 0 the buffer's
      // first row crept across the channel walls (4 mm over its 0.4 m at the airfoil case's
      // dx = 0.1 m) and was taken back as fluid behind them.
      if (x >= out_end || (z == Zone::outlet && !in_y)) {
        if (z == Zone::fluid && count) counters_.mass_out += s.m[i];
        removed_[i] = 1;
        any_removed = true;
        continue;
      }
      if (z == Zone::outlet) s.rho[i] = rho_out_;
    }
    s.zone[i] = z;
  }
  if (count) {
    counters_.flux_in_integral += dt * (inlet_ ? slab_in / w_in : 0.0);
    counters_.flux_out_integral += dt * (outlet_ ? slab_out / w_out : 0.0);
    counters_.flux_time += dt;
  }
  for (const std::size_t i : crossed_inlet_) spawn_inlet_particle(s, i, t);
  if (any_removed) {
    removed_.resize(s.size(), 0);  // the new inlet particles stay
    s.remove_flagged(removed_);
  }
}

}  // namespace ghostfsi::boundary
