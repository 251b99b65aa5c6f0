// Shared helpers for tests: small case files written from text.
#pragma once

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <string>
#include <vector>

#include "case/case.hpp"
#include "case/reader.hpp"
#include "integrator/simulation.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi::testing {

// Kinetic plus acoustic energy of a small perturbation of rest at density rho0 and sound speed
// c: sum m (|v|^2 + c^2 (rho - rho0)^2 / rho0^2) / 2, J per unit depth.
inline double acoustic_energy(const sph::FluidState& f, double rho0, double c) {
  double e = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double d = f.rho[i] - rho0;
    e += 0.5 * f.m[i] * (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + c * c * d * d / (rho0 * rho0));
  }
  return e;
}

// The repository's Taylor-Green case with overrides, e.g. {"fluid.dx=0.02"}.
inline Case taylor_green_case(const std::vector<std::string>& overrides) {
  return load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/taylor_green.toml", overrides);
}

// s with the first occurrence of `from` replaced by `to`; a test failure if there is none.
inline std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

inline Case case_from_text(const std::string& text, const std::string& file = "test.toml") {
  return load_case(CaseDocument::from_text(text, file));
}

// Runs a channel scene to its end: the relative L2 velocity error against the Poiseuille or
// Couette series at the first step at or after t_transient, and at the end.
struct ChannelRunErrors {
  double transient, final;
};
inline ChannelRunErrors run_channel_errors(Simulation& sim, double t_transient = 0.0225) {
  sim.initialise();
  double transient = -1.0;
  while (!sim.finished()) {
    sim.step();
    if (transient < 0.0 && sim.time() >= t_transient) transient = sim.poiseuille_error();
  }
  return {transient, sim.poiseuille_error()};
}

// Two fluid states equal bit for bit (thread-count and restart determinism).
inline void expect_same_fluid(const sph::FluidState& a, const sph::FluidState& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.id, b.id);
}

// Runs make_and_step() once with 1 and once with 2 OpenMP threads and compares the fluids.
template <class F>
void expect_thread_count_invariant(F&& make_and_step) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const sph::FluidState a = make_and_step();
  omp_set_num_threads(2);
  const sph::FluidState b = make_and_step();
  omp_set_num_threads(before);
  expect_same_fluid(a, b);
}

}  // namespace ghostfsi::testing
