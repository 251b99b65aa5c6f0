// Open boundaries normal to x: a velocity inlet and a pressure outlet, each a buffer of
// particle columns inside the domain (section 7.3, (35)-(36)).
//
// Buffer particles are ordinary neighbours in every pair sum, so the fluid next to an opening
// has a full support; only their own motion is prescribed:
//   inlet:  velocity (35) ramped by (36); density by continuity (6), so the inlet pressure
//           follows the fluid downstream (zero gradient) instead of being imposed.
//   outlet: density of the prescribed pressure (10); velocity by (7), so the fluid's pressure
//           pushes the buffer out and the walls keep it in the channel. (Frozen velocities
//           would leave the buffer that starts at rest standing still, a wall across the
//           outlet.)
// Inlet particles that cross the inlet plane become fluid, and a new one starts one buffer
// length upstream on the same row; fluid that crosses the outlet plane joins the outlet buffer
// and is removed at its far end. The mass that crosses either plane is the mass flux.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "case/case.hpp"
#include "sph/fluid_model.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi::boundary {

// (35) with the ramp (36): the inflow x-velocity at height y and time t, m/s.
[[nodiscard]] double inflow_velocity(const InletSpec& in, double y, double t);

// Counters of what crossed the open boundaries, kept across restarts.
struct OpenBoundaryCounters {
  double mass_in = 0.0;    // kg per m depth that crossed the inlet plane since flux_t_from
  double mass_out = 0.0;   // ... the outlet plane
  double mass_lost = 0.0;  // fluid that left upstream through the inlet buffer (backflow)
  // Time integrals from flux_t_from of the mass flux through a slab of the buffer's width
  // downstream of the inlet plane and upstream of the outlet plane, sum m vx / width: a smooth
  // estimate, where counting crossings jumps by a whole column of particles at a time.
  double flux_in_integral = 0.0, flux_out_integral = 0.0;  // kg/m
  double flux_time = 0.0;                                  // s
  std::int64_t next_id = 0;
};

// Which buffer of the case a point lies in (Zone::fluid: none); the initial state fills the
// buffers before the fluid regions.
[[nodiscard]] sph::Zone buffer_zone_at(const Case& c, double x, double y);

class OpenBoundaries {
 public:
  OpenBoundaries() = default;
  OpenBoundaries(const Case& c, const sph::FluidModel& model);
  [[nodiscard]] bool active() const { return inlet_ || outlet_; }

  // The initial buffer particles' velocity and density are those of the boundary at t = 0.
  void initialise(sph::FluidState& s);
  // After a rate evaluation: buffer particles follow their prescribed motion, not the forces.
  void impose_rates(sph::FluidState& s) const;
  // At the end of a step of dt that ends at t: prescribed values, zone changes, new and
  // removed particles, the mass-flux integrals.
  void update(sph::FluidState& s, double t, double dt);

  [[nodiscard]] OpenBoundaryCounters& counters() { return counters_; }
  [[nodiscard]] const OpenBoundaryCounters& counters() const { return counters_; }

 private:
  void spawn_inlet_particle(sph::FluidState& s, std::size_t parent, double t);

  std::optional<InletSpec> inlet_;
  std::optional<OutletSpec> outlet_;
  double dx_ = 0.0;
  double rho_out_ = 0.0;  // density of the outlet pressure (10)
  double flux_t_from_ = 0.0;
  OpenBoundaryCounters counters_;
  std::vector<std::size_t> crossed_inlet_;  // scratch of update(), kept to avoid reallocation
  std::vector<std::uint8_t> removed_;
};

}  // namespace ghostfsi::boundary
