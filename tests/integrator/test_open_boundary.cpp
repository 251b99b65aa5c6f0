// Open boundaries: the inflow profile (35)-(36), mass bookkeeping through the buffers, and the
// steady mass flux through the inlet and outlet planes of cases/open_channel.toml.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary/open_boundary.hpp"
#include "case/case.hpp"
#include "integrator/simulation.hpp"
#include "io/summary.hpp"
#include "sph/fluid_model.hpp"
#include "sph/initial_state.hpp"

namespace ghostfsi {
namespace {

Case open_channel(const std::vector<std::string>& overrides) {
  return load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/open_channel.toml", overrides);
}

double fluid_mass(const sph::FluidState& s) {
  double m = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) m += s.zone[i] == sph::Zone::fluid ? s.m[i] : 0.0;
  return m;
}

TEST(OpenBoundary, InflowProfileIsTheParabolaOfEq35WithTheRampOfEq36) {
  InletSpec in;
  in.y_min = 0.0;
  in.y_max = 0.41;
  in.mean_velocity = 1.0;
  in.ramp_time = 2.0;
  EXPECT_NEAR(boundary::inflow_velocity(in, 0.205, 5.0), 1.5, 1e-14);  // peak 1.5 U
  EXPECT_NEAR(boundary::inflow_velocity(in, 0.0, 5.0), 0.0, 1e-14);
  EXPECT_NEAR(boundary::inflow_velocity(in, 0.41, 5.0), 0.0, 1e-14);
  EXPECT_NEAR(boundary::inflow_velocity(in, 0.205, 1.0), 0.75, 1e-14);  // (1 - cos(pi/2)) / 2
  EXPECT_NEAR(boundary::inflow_velocity(in, 0.205, 0.0), 0.0, 1e-14);
  // Its mean over the opening is U-bar (midpoint rule, exact to O(1/n^2)).
  const int n = 1000;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += boundary::inflow_velocity(in, 0.41 * (k + 0.5) / n, 3.0);
  EXPECT_NEAR(sum / n, 1.0, 1e-5);
}

// A buffer particle that leaves the outlet buffer through its sides (across a channel wall,
// which pushes it back only as hard as the outlet pressure does) leaves the scene; it is not
// taken back as fluid behind the wall, and the outflow counted when it entered stays.
TEST(OpenBoundary, OutletBufferParticleOutThroughTheSideLeavesTheScene) {
  const Case c = open_channel({"fluid.dx=0.02", "analysis.flux_t_from=0"});
  sph::FluidState s = sph::make_initial_state(c);
  boundary::OpenBoundaries ob(c, sph::make_fluid_model(c.fluid));
  ob.initialise(s);
  std::size_t k = s.size();
  for (std::size_t i = 0; i < s.size() && k == s.size(); ++i)
    if (s.zone[i] == sph::Zone::outlet && s.y[i] < 0.02) k = i;
  ASSERT_LT(k, s.size());
  const std::int64_t id = s.id[k];
  s.y[k] = -1e-4;  // 0.1 mm below the lower wall
  const double out_before = ob.counters().mass_out;
  const std::size_t n_before = s.size();
  ob.update(s, 1.0, 1e-4);
  EXPECT_EQ(s.size(), n_before - 1);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_NE(s.id[i], id);
  EXPECT_EQ(ob.counters().mass_out, out_before);
}

// Every kilogram is accounted for: the fluid's mass changes by what crossed the planes.
TEST(OpenBoundary, FluidMassChangesByTheMassThroughTheInletAndOutletPlanes) {
  Simulation sim(open_channel({"fluid.dx=0.02", "time.t_end=1.5", "analysis.flux_t_from=0"}));
  sim.initialise();
  const double m0 = fluid_mass(sim.fluid());
  while (!sim.finished()) sim.step();
  const auto& c = sim.open_boundaries().counters();
  ASSERT_GT(c.mass_in, 0.0);
  ASSERT_GT(c.mass_out, 0.0);
  EXPECT_NEAR(fluid_mass(sim.fluid()) - m0, c.mass_in - c.mass_out - c.mass_lost, 1e-12 * m0);
}

// At steady flow the inlet and outlet mass fluxes agree to 1 % (the bound), and the
// inflow is rho0 U H within the lattice quantisation of the inlet rows (20 rows: 1 %). The
// fluid's mass content swings slowly by +-2 % of a second's flux once the ramp is over
// (measured: outflow/inflow 1.020 over 2-4 s, 0.982 over 4-6 s at dx = 0.02), so the average
// runs over 4 s.
TEST(OpenBoundary, SteadyMassFluxesThroughInletAndOutletAgree) {
  Simulation sim(open_channel({"fluid.dx=0.02", "time.t_end=6", "analysis.flux_t_from=2"}));
  sim.initialise();
  while (!sim.finished()) sim.step();
  io::Summary s;
  sim.add_analysis(s);
  auto number = [&](const char* key) { return std::get<double>(*s.find(key)); };
  const double in = number("inflow_rate"), out = number("outflow_rate");
  EXPECT_NEAR(out / in, 1.0, 0.01);
  EXPECT_NEAR(in / (1000.0 * 0.2 * 0.41), 1.0, 0.01);
  EXPECT_EQ(number("backflow_mass"), 0.0);
}

}  // namespace
}  // namespace ghostfsi
