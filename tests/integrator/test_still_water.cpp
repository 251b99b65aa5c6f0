// Still water in the paper's tank (section 7.1) with ghost walls at dx = 0.1 to t = 5 s, the
// repository's case files: issue 4's bounds on the hydrostatic pressure along x = 2 and on M0,
// and the tank of 44 wall elements against the tank of 122.
// Measured when written (h/dx = 1.25): pressure 0.87 % (122) and 1.02 % (44), M0 0.012 and
// 0.015, the two profiles 0.35 % apart; at h/dx = 1.3 the interior lattice's M1'_zz = 1.0105
// leaves the pressure 1 % low at depth and the 122-element error is 1.21 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "case/case.hpp"
#include "integrator/simulation.hpp"
#include "io/summary.hpp"

namespace ghostfsi {
namespace {

struct StillWaterRun {
  double pressure_l2_error, m0_max_error;
  std::map<std::uint32_t, double> line_pressure;  // by particle id, |x - 2| <= dx at t = 5 s
};

StillWaterRun run_tank(const std::string& name) {
  Simulation sim(load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/" + name + ".toml"));
  sim.initialise();
  while (!sim.finished()) sim.step();
  io::Summary s;
  sim.add_analysis(s);
  StillWaterRun r{std::get<double>(*s.find("pressure_l2_error")),
                  std::get<double>(*s.find("m0_max_error")),
                  {}};
  const auto& f = sim.fluid();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::abs(f.x[i] - 2.0) <= sim.scene_case().fluid.dx) r.line_pressure[f.id[i]] = f.p[i];
  return r;
}

TEST(StillWater, GhostWallsHoldTheHydrostaticPressureForAnyElementSize) {
  const StillWaterRun fine = run_tank("still_water");
  const StillWaterRun coarse = run_tank("still_water_44");
  // Issue 4: below 1 % at dx = 0.1 (122 elements) and M0 within 0.02 of 1 from the floor to 2h
  // below the surface.
  EXPECT_LT(fine.pressure_l2_error, 0.01);
  EXPECT_LT(fine.m0_max_error, 0.02);
  EXPECT_LT(coarse.m0_max_error, 0.02);
  // Fig. 8-9's claim that the element size does not matter: the profiles along x = 2, particle
  // by particle, within 0.5 % (relative L2) of each other.
  double d2 = 0.0, p2 = 0.0;
  std::size_t common = 0;
  for (const auto& [id, p] : fine.line_pressure) {
    const auto it = coarse.line_pressure.find(id);
    if (it == coarse.line_pressure.end()) continue;
    ++common;
    d2 += (p - it->second) * (p - it->second);
    p2 += p * p;
  }
  ASSERT_GT(common, 30U);  // 2-3 columns of 20 rows stay near the line in still water
  EXPECT_LT(std::sqrt(d2 / p2), 0.005);
}

}  // namespace
}  // namespace ghostfsi
