// The NACA body in a fluid: cases/naca_still.toml, coarsened; about 20 s, so not in "unit".
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "case/case.hpp"
#include "case/reader.hpp"
#include "fem/structure.hpp"
#include "geometry/naca.hpp"
#include "integrator/simulation.hpp"

namespace ghostfsi {
namespace {

const std::string kSource = GHOSTFSI_SOURCE_DIR;

// The profile of cases/naca_still.toml at the coarsened element size.
geometry::NacaGeometry still_case_profile() {
  geometry::NacaGeometry g;
  g.profile = geometry::naca_from_code("5515");
  g.profile.chord = 2.0;
  g.profile.leading_edge = {1.0, 1.4};
  g.profile.angle_of_attack = 15.0 * M_PI / 180.0;
  g.element_size = 0.025;
  return g;
}

// cases/naca_still.toml coarsened to dx = 0.05 m (segments dx/2): the ghost forces on the
// airfoil's segments add up to its buoyancy rho g A upwards and no sideways force. Measured:
// +10 % at t = 0 (the lattice next to a curved wall), +3.7 % averaged over the first 0.2 s
// (at dx = 0.025: -15 % and +0.5 %); a flipped normal or a lost surface would be off by 100 %.
TEST(NacaCase, SubmergedAirfoilFeelsItsBuoyancy) {
  std::ifstream in(kSource + "/cases/naca_still.toml");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  // The body and its exclusion alike (--set cannot reach into [[arrays]]).
  for (std::size_t p; (p = text.find("element_size = 0.0125")) != std::string::npos;) {
    text.replace(p, 21, "element_size = 0.025 ");
  }
  const Case c = load_case(CaseDocument::from_text(text, kSource + "/cases/naca_still.toml",
                                                   {"fluid.dx=0.05", "time.t_end=0.2"}));
  Simulation sim(c);
  sim.initialise();
  const fem::Structure& st = *sim.structure();
  const int body = st.body_index("airfoil");
  auto force = [&] {
    std::array<double, 2> f{0.0, 0.0};
    for (std::size_t s = 0; s < st.segments().size(); ++s) {
      if (st.segments()[s].body != body) continue;
      f[0] += sim.segment_force_x()[s];
      f[1] += sim.segment_force_y()[s];
    }
    return f;
  };
  const double area = geometry::naca_shape(still_case_profile()).area();
  const double buoyancy = 1000.0 * 9.81 * area;
  const auto f0 = force();
  std::array<double, 2> mean{0.0, 0.0};
  int n = 0;
  while (!sim.finished()) {
    sim.step();
    const auto f = force();
    mean[0] += f[0];
    mean[1] += f[1];
    ++n;
  }
  mean = {mean[0] / n, mean[1] / n};
  std::printf("buoyancy %.1f N/m; t = 0: %.1f, %.1f; mean over 0.2 s: %.1f, %.1f\n", buoyancy,
              f0[0], f0[1], mean[0], mean[1]);
  EXPECT_NEAR(f0[1], buoyancy, 0.15 * buoyancy);
  EXPECT_NEAR(f0[0], 0.0, 0.02 * buoyancy);
  EXPECT_NEAR(mean[1], buoyancy, 0.06 * buoyancy);
  EXPECT_NEAR(mean[0], 0.0, 0.02 * buoyancy);
}

}  // namespace
}  // namespace ghostfsi
