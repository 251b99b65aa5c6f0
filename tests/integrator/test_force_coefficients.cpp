// [[force]] columns: the pressure and viscous parts (issue 5), the coefficients and the Strouhal
// number of [[analysis.oscillation]] (the airfoil's cd, cl and St, issue 6), on scenes small
// enough for a unit test.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "../test_support.hpp"
#include "case/case_error.hpp"
#include "integrator/probes.hpp"
#include "integrator/simulation.hpp"
#include "io/summary.hpp"

namespace ghostfsi {
namespace {

std::string case_text(const std::string& name) {
  std::ifstream in(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/" + name + ".toml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The still-water tank with the floor's force as coefficients on rho = 1000, U = 2, L = 4.
std::string tank_with_floor_force(const std::string& more = "") {
  return case_text("still_water") + R"(
[[force]]
name = "floor"
bodies = ["bottom"]
coefficient = { density = 1000.0, velocity = 2.0, length = 4.0 }
)" + more;
}

// Samples the probes of the scene of c into rec once: at t = 0, or at its end.
void sample_scene(const Case& c, ProbeRecorder& rec, bool run_to_end = false) {
  Simulation sim(c);
  sim.initialise();
  while (run_to_end && !sim.finished()) sim.step();
  rec.sample(sim);
}

TEST(ForceCoefficients, AreTheForceOverHalfRhoUSquaredL) {
  const Case c = testing::case_from_text(tank_with_floor_force());
  ProbeRecorder rec(c, ::testing::TempDir());
  sample_scene(c, rec);
  const auto& row = rec.rows();
  const double fy = row[rec.column("floor.fy", "")];
  const double q = 0.5 * 1000.0 * 2.0 * 2.0 * 4.0;  // N/m per unit coefficient
  EXPECT_DOUBLE_EQ(row[rec.column("floor.cy", "")], fy / q);
  EXPECT_DOUBLE_EQ(row[rec.column("floor.cx", "")], row[rec.column("floor.fx", "")] / q);
  // The floor carries the water: rho g H L = 78 480 N/m downwards, less what the side walls'
  // ghosts take near the corners, so within a few per cent.
  EXPECT_NEAR(fy, -1000.0 * 9.81 * 2.0 * 4.0, 0.05 * 78480.0);
}

// The analysis of a synthetic cl = 0.8 + 0.1 sin(2 pi f t), sampled every dt to t_end, in
// column floor.cy of the case's probes.csv rows (the other columns zero).
io::Summary analyse_synthetic_cl(const Case& c, double f, double dt, double t_end) {
  ProbeRecorder rec(c, ::testing::TempDir());
  const std::size_t cols = rec.num_columns(), cy = rec.column("floor.cy", "");
  std::vector<double> rows;
  for (int k = 0; k * dt <= t_end * (1.0 + 1e-12); ++k) {
    std::vector<double> r(cols, 0.0);
    r[0] = k * dt;
    r[cy] = 0.8 + 0.1 * std::sin(2.0 * M_PI * f * r[0]);
    rows.insert(rows.end(), r.begin(), r.end());
  }
  rec.resume(rows);
  io::Summary s;
  rec.add_analysis(s);
  return s;
}

TEST(ForceCoefficients, StrouhalNumberIsTheFrequencyTimesLOverU) {
  const Case c = testing::case_from_text(tank_with_floor_force(R"(
[[analysis.oscillation]]
name = "cl"
signal = "floor.cy"
periods = 2
strouhal = { length = 2.0, velocity = 0.15 }
)"));
  // f = 0.0405 Hz (St = 0.54), sampled at 1 s for 200 s.
  const double f = 0.0405;
  const io::Summary s = analyse_synthetic_cl(c, f, 1.0, 200.0);
  EXPECT_NEAR(std::get<double>(*s.find("strouhal")), f * 2.0 / 0.15, 0.01 * 0.54);
  EXPECT_NEAR(std::get<double>(*s.find("cl_mean")), 0.8, 0.005);
  EXPECT_NEAR(std::get<double>(*s.find("cl_amplitude")), 0.1, 0.005);
}

// Steady Poiseuille flow: the plates carry the whole driving force, M g_x = rho L W g_x
// = 5e-8 N/m, nearly all as shear (9). Measured: total 4.99975e-8, viscous 4.932e-8, pressure
// 6.7e-10 (1.35 %). The pressure part along the plates is the ghosts' hydrostatic state (29)
// extrapolating the driving force rho g_x along the wall, a gradient the periodic channel does
// not have; the bound on it is 2 % of the drive.
TEST(ForceCoefficients, PoiseuillePlatesCarryTheDrivingForceAsShear) {
  const Case c = testing::case_from_text(case_text("poiseuille") + R"(
[[force]]
name = "plates"
bodies = ["lower_plate", "upper_plate"]
)");
  ProbeRecorder rec(c, ::testing::TempDir());
  sample_scene(c, rec, true);
  const auto& row = rec.rows();
  const double fx = row[rec.column("plates.fx", "")];
  const double fxv = row[rec.column("plates.fx_viscous", "")];
  const double fxp = row[rec.column("plates.fx_pressure", "")];
  const double drive = 1000.0 * 1e-3 * 2.5e-4 * 2e-4;
  EXPECT_DOUBLE_EQ(fxp + fxv, fx);
  EXPECT_NEAR(fx, drive, 0.01 * drive);  // steady: the fluid's momentum balance
  EXPECT_LT(std::abs(fxp), 0.02 * drive);
  EXPECT_GT(fxv, 0.98 * drive);
}

TEST(ForceCoefficients, InviscidWallForceHasNoViscousPart) {
  const Case c = testing::case_from_text(tank_with_floor_force());
  ProbeRecorder rec(c, ::testing::TempDir());
  sample_scene(c, rec);
  const auto& row = rec.rows();
  EXPECT_EQ(row[rec.column("floor.fy_viscous", "")], 0.0);
  EXPECT_EQ(row[rec.column("floor.fy_pressure", "")], row[rec.column("floor.fy", "")]);
}

// A 5 s moving average set for a 0.04 Hz shedding keeps 12 % of a 0.51 Hz wiggle: periods found
// there are leaked noise, and the analysis says so (NaN) instead of St = 6.8; the mean is the
// window's time average.
TEST(ForceCoefficients, PeriodsTheSmoothingWindowRemovedGiveNoResult) {
  const Case c = testing::case_from_text(tank_with_floor_force(R"(
[[analysis.oscillation]]
name = "cl"
signal = "floor.cy"
periods = 2
smooth = 5.0
strouhal = { length = 2.0, velocity = 0.15 }
)"));
  const io::Summary s = analyse_synthetic_cl(c, 0.51, 0.1, 200.0);
  EXPECT_TRUE(std::isnan(std::get<double>(*s.find("strouhal"))));
  EXPECT_TRUE(std::isnan(std::get<double>(*s.find("cl_amplitude"))));
  EXPECT_NEAR(std::get<double>(*s.find("cl_mean")), 0.8, 1e-3);
  EXPECT_EQ(std::get<std::int64_t>(*s.find("cl_periods")), 0);
}

TEST(ForceCoefficients, StrouhalOfASteadySignalIsACaseError) {
  EXPECT_THROW(testing::case_from_text(tank_with_floor_force(R"(
[[analysis.oscillation]]
name = "cl"
signal = "floor.cy"
periods = 0
strouhal = { length = 2.0, velocity = 0.15 }
)")),
               CaseError);
  EXPECT_THROW(testing::case_from_text(testing::replace_once(tank_with_floor_force(),
                                                             "velocity = 2.0", "velocity = -2.0")),
               CaseError);
}

}  // namespace
}  // namespace ghostfsi
