// Turek-Hron CSM1 and CSM3 on the 40 x 4 bar (label "regression": seconds, not milliseconds).
// The finer tables come from benchmarks/fem_csm and benchmarks/csm_sweep (src/fem/NOTES.md).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/oscillation.hpp"
#include "csm_bar.hpp"
#include "fem/meshers.hpp"
#include "fem/selection.hpp"
#include "fem/structure.hpp"

namespace ghostfsi::fem {
namespace {

StructureSpec csm(double damping) {
  return testing::csm_bar(damping);
}

TEST(TurekHron, Csm1StaticTipWithinOnePercent) {
  Structure s(csm(14.0));
  const int a = s.add_point_probe(0.6, 0.2);
  for (int k = 0; k < 300; ++k) s.advance(0.01, 0.01 * k);
  const auto u = s.displacement_at(a);
  EXPECT_NEAR(u[0], -7.187e-3, 0.01 * 7.187e-3);
  EXPECT_NEAR(u[1], -66.10e-3, 0.01 * 66.10e-3);
}

TEST(TurekHron, Csm3OscillationWithinTargets) {
  Structure s(csm(0.0));
  const int a = s.add_point_probe(0.6, 0.2);
  std::vector<double> t{0.0}, uy{0.0};
  for (int k = 0; k < 10000; ++k) {
    s.advance(1e-3, 1e-3 * k);
    t.push_back(1e-3 * (k + 1));
    uy.push_back(s.displacement_at(a)[1]);
  }
  const auto o = analysis::analyse_oscillation(t, uy);
  ASSERT_TRUE(o.ok);
  EXPECT_NEAR(o.mean, -63.607e-3, 0.02 * 63.607e-3);
  EXPECT_NEAR(o.amplitude, 65.160e-3, 0.02 * 65.160e-3);
  EXPECT_NEAR(o.frequency, 1.0995, 0.01 * 1.0995);
}

}  // namespace
}  // namespace ghostfsi::fem
