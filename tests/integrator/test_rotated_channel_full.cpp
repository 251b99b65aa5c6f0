// Issue 4 at full resolution (label validation, about 3.5 CPU minutes on one core): the
// repository's cases/poiseuille_rotated.toml (30 deg, random elements 0.3-3 dx) against
// cases/poiseuille_closed.toml (along x, one element per dx), 40 particles across, to 0.5 s.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "case/case.hpp"
#include "integrator/simulation.hpp"

namespace {

struct Errors {
  double transient, final;
};

Errors run(const std::string& name, const std::vector<std::string>& overrides) {
  auto c = ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/" + name + ".toml",
                                    overrides);
  ghostfsi::Simulation sim(c);
  sim.initialise();
  double transient = -1.0;
  while (!sim.finished()) {
    sim.step();
    if (transient < 0.0 && sim.time() >= c.poiseuille->t_transient) {
      transient = sim.poiseuille_error();
    }
  }
  return {transient, sim.poiseuille_error()};
}

class RotatedChannelFull : public ::testing::TestWithParam<const char*> {};

TEST_P(RotatedChannelFull, WithinOneAndAHalfTimesTheAlignedAndTheWindowIsClean) {
  const std::string method = fmt::format("boundary.method=\"{}\"", GetParam());
  const Errors aligned = run("poiseuille_closed", {method});
  const Errors rotated = run("poiseuille_rotated", {method});
  // The periodic channel at the same end time: what the closed channel's window must show if
  // the ends' disturbance has not reached it.
  const Errors periodic = run("poiseuille", {method, "time.t_end=0.5"});
  fmt::print(
      "{}: t = 0.0225 s / 0.5 s: periodic {:.6g} / {:.6g}, aligned {:.6g} / {:.6g}, "
      "rotated {:.6g} / {:.6g}\n",
      GetParam(), periodic.transient, periodic.final, aligned.transient, aligned.final,
      rotated.transient, rotated.final);
  EXPECT_LE(rotated.transient, 1.5 * aligned.transient);
  EXPECT_LE(rotated.final, 1.5 * aligned.final);
  // Measured: the same to 0.2 % (ghost 0.1504 against 0.1502 %); the error profile rises by
  // several % in the 0.5 mm just outside the window, so a window the ends reach shows here.
  EXPECT_NEAR(aligned.transient, periodic.transient, 0.02 * periodic.transient);
  EXPECT_NEAR(aligned.final, periodic.final, 0.02 * periodic.final);
}

INSTANTIATE_TEST_SUITE_P(BothMethods, RotatedChannelFull, ::testing::Values("ghost", "mirror"));

}  // namespace
