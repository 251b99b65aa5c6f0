// The coupled Turek-Hron FSI2 scene at dx = 0.01 through the start-up window where the
// coupling went unstable: the staggered scheme inverted an element at t = 0.36-0.43 s; the
// synchronised one at the fluid's usual step (cfl_acoustic 0.25) had the bar's surface nodes at
// 0.42-0.67 m/s by t = 1 s while its density predictor used the rate of t_n over the whole
// step, and 0.013 m/s at half the step; with the rate extrapolated to mid-step they stay at
// about 0.02 m/s at 0.25, the case's step. It must stay stable, keep (27) to round-off in every
// evaluation, and no fluid particle may be found inside a body.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "boundary/penetration.hpp"
#include "case/case.hpp"
#include "integrator/simulation.hpp"
#include "io/summary.hpp"

namespace ghostfsi {
namespace {

TEST(TurekHronFsi2, CoarseStartUpIsStableConservesMomentumAndKeepsFluidOutOfBodies) {
  Simulation sim(load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/turek_hron_fsi2.toml",
                                {"fluid.dx=0.01", "time.t_end=1.0", "analysis.flux_t_from=0.5"}));
  sim.initialise();
  double node_speed_max = 0.0;
  std::int64_t inside = 0;
  const auto& st = *sim.structure();
  while (!sim.finished()) {
    ASSERT_NO_THROW(sim.step()) << "t = " << sim.time();
    const auto& f = sim.fluid();
    if (sim.steps() % 50 == 0)
      inside +=
          boundary::count_penetrations(sim.grid(), sim.walls(), f.x.data(), f.y.data(), f.size());
    for (int i = 0; i < st.num_nodes(); ++i)
      node_speed_max = std::max(node_speed_max, std::hypot(st.vx()[i], st.vy()[i]));
  }
  io::Summary s;
  sim.add_analysis(s);
  // Round-off of sums over 12 000 particles and 1300 segments: 1e-12 of sum m |a - g|.
  EXPECT_LT(std::get<double>(*s.find("momentum_residual_max")), 1e-12);
  // The inflow's mean is 0.5 m/s at t = 1 s; a stable bar's nodes move at a few per cent of
  // it, the unstable ones at 0.4 m/s and more.
  EXPECT_LT(node_speed_max, 0.1);
  EXPECT_EQ(inside, 0);
}

}  // namespace
}  // namespace ghostfsi
