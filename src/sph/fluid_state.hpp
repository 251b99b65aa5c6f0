// Fluid particles as structure of arrays. A rank will hold [0, n_owned) owned particles and
// halo copies after them; until the MPI issue lands every particle is owned.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ghostfsi::sph {

// Fluid particles proper, or particles of an open boundary's buffer (boundary/open_boundary):
// an inlet's carry the prescribed velocity, an outlet's the prescribed pressure.
enum class Zone : std::uint8_t { fluid = 0, inlet = 1, outlet = 2 };

struct PermuteScratch;

struct FluidState {
  // Primary state, advanced by the integrator (SI units).
  std::vector<double> x, y;    // position, m
  std::vector<double> vx, vy;  // velocity, m/s
  std::vector<double> rho;     // density, kg/m^3
  std::vector<double> p;       // pressure, Pa
  std::vector<double> m;       // mass, kg (per unit depth)
  std::vector<std::int64_t> id;
  std::vector<Zone> zone;  // all fluid in a closed scene
  // Rates of the last evaluation, needed by the next kick.
  std::vector<double> ax, ay, drho;
  // The density rate of the evaluation before it: the evaluation's predicted density
  // extrapolates the rate to the middle of the step from the two (Simulation::evaluate_rates).
  std::vector<double> drho_prev;
  // Particle displacement (12) from the last evaluation, applied in the next drift.
  std::vector<double> shift_x, shift_y;

  std::size_t n_owned = 0;

  [[nodiscard]] std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Reorders every array so that new[k] = old[order[k]]. `scratch` is kept by the caller to
  // avoid reallocation.
  void permute(const std::vector<std::uint32_t>& order, PermuteScratch& scratch);
  // Appends a copy of particle i (the caller then sets what differs) and returns its index.
  std::size_t push_copy(std::size_t i);
  // The zone of each of the first n particles as integers (0 fluid, 1 inlet, 2 outlet), for files.
  [[nodiscard]] std::vector<std::int64_t> zone_codes(std::size_t n) const;
  // Removes the particles whose flag is set, keeping the others in order.
  void remove_flagged(const std::vector<std::uint8_t>& flag);

  // Every per-particle array, for operations that treat them alike.
  template <class F>
  void for_each_array(F&& f) {
    for (auto* a :
         {&x, &y, &vx, &vy, &rho, &p, &m, &ax, &ay, &drho, &drho_prev, &shift_x, &shift_y})
      f(*a);
    f(id);
    f(zone);
  }
  template <class F>
  void for_each_array(F&& f) const {
    for (auto* a :
         {&x, &y, &vx, &vy, &rho, &p, &m, &ax, &ay, &drho, &drho_prev, &shift_x, &shift_y})
      f(*a);
    f(id);
    f(zone);
  }
  // f(a, b) for every per-particle array a of this state and the same array b of `other`.
  template <class F>
  void for_each_array_with(FluidState& other, F&& f) {
    f(x, other.x), f(y, other.y), f(vx, other.vx), f(vy, other.vy), f(rho, other.rho);
    f(p, other.p), f(m, other.m), f(ax, other.ax), f(ay, other.ay), f(drho, other.drho);
    f(drho_prev, other.drho_prev);
    f(shift_x, other.shift_x), f(shift_y, other.shift_y), f(id, other.id), f(zone, other.zone);
  }
};

struct PermuteScratch {
  FluidState arrays;
  std::vector<std::uint32_t> moved;  // the k with order[k] != k
};

}  // namespace ghostfsi::sph
