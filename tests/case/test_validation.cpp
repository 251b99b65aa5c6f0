// Bad input stops with a message that names the file, the line, the key and the fix.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../test_support.hpp"
#include "case/case_error.hpp"
#include "integrator/simulation.hpp"

namespace {

using ghostfsi::CaseError;

const char* const base = R"(# line 1
[case]
name = "box"

[domain]
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 1.0
periodic_x = true
periodic_y = true

[fluid]
rho0 = 1000.0
nu = 1e-3
c0 = 10.0
dx = 0.05

[time]
t_end = 0.1

[[fluid.region]]
shape = "rectangle"
x_min = 0.0
x_max = 1.0
y_min = 0.0
y_max = 1.0
)";

// The message of the CaseError thrown while loading (and building) the case.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    const auto c =
        ghostfsi::load_case(ghostfsi::CaseDocument::from_text(text, "box.toml", overrides));
    ghostfsi::Simulation sim(c);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseValidation, TheBaseCaseIsValid) {
  EXPECT_EQ(error_of(base), "");
}

TEST(CaseValidation, UnknownKeyNamesLineAndSuggestion) {
  const auto e = error_of(ghostfsi::testing::replace_once(base, "rho0 = 1000.0", "rhoo = 1000.0"));
  // The missing rho0 is found first; with both present the typo itself is reported.
  EXPECT_NE(e.find("missing required key 'fluid.rho0'"), std::string::npos) << e;
  const auto e2 =
      error_of(ghostfsi::testing::replace_once(base, "nu = 1e-3", "nu = 1e-3\nviscosity = 2.0"));
  EXPECT_NE(e2.find("box.toml:16:"), std::string::npos) << e2;
  EXPECT_NE(e2.find("unknown key 'fluid.viscosity'"), std::string::npos) << e2;
  EXPECT_NE(e2.find("Allowed in [fluid]"), std::string::npos) << e2;
  const auto e3 = error_of(
      ghostfsi::testing::replace_once(base, "t_end = 0.1", "t_end = 0.1\ncfl_acustic = 0.2"));
  EXPECT_NE(e3.find("did you mean 'time.cfl_acoustic'"), std::string::npos) << e3;
}

TEST(CaseValidation, UnknownSection) {
  const auto e = error_of(std::string(base) + "\n[fluids]\nrho0 = 1.0\n");
  EXPECT_NE(e.find("unknown key 'fluids'"), std::string::npos) << e;
}

TEST(CaseValidation, MissingKeyNamesSectionAndUnit) {
  const auto e = error_of(ghostfsi::testing::replace_once(base, "dx = 0.05", ""));
  EXPECT_NE(e.find("box.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("missing required key 'fluid.dx'"), std::string::npos) << e;
  EXPECT_NE(e.find("particle spacing, m"), std::string::npos) << e;
}

TEST(CaseValidation, NegativeDensity) {
  const auto e = error_of(ghostfsi::testing::replace_once(base, "rho0 = 1000.0", "rho0 = -1000.0"));
  EXPECT_NE(e.find("box.toml:14:"), std::string::npos) << e;
  EXPECT_NE(e.find("fluid.rho0"), std::string::npos) << e;
  EXPECT_NE(e.find("must be positive"), std::string::npos) << e;
}

TEST(CaseValidation, WallAccelerationAverageNeedsAStep) {
  const auto e = error_of(std::string(base) + "\n[boundary]\nwall_acceleration_steps = 0\n");
  EXPECT_NE(e.find("boundary.wall_acceleration_steps"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 1"), std::string::npos) << e;
}

// A form of the ghosts' pressure term with mirror walls would be ignored: it is refused.
TEST(CaseValidation, CalibratedGhostPressureNeedsGhosts) {
  const auto e = error_of(std::string(base) +
                          "\n[boundary]\nmethod = \"mirror\"\nghost_pressure = \"calibrated\"\n");
  EXPECT_NE(e.find("boundary.ghost_pressure"), std::string::npos) << e;
  EXPECT_NE(e.find("method = \"mirror\""), std::string::npos) << e;
}

// Joining the ghosts' straight runs means nothing to mirror walls: refused, like the above.
TEST(CaseValidation, JoinedStraightRunsNeedGhosts) {
  const auto e = error_of(std::string(base) +
                          "\n[boundary]\nmethod = \"mirror\"\njoin_straight_runs = true\n");
  EXPECT_NE(e.find("boundary.join_straight_runs"), std::string::npos) << e;
  EXPECT_NE(e.find("method = \"mirror\""), std::string::npos) << e;
  EXPECT_EQ(error_of(std::string(base) + "\n[boundary]\njoin_straight_runs = true\n"), "");
}

// The hydrostatic form of (14) needs the correction on, a body force, and no periodic direction
// along that force (a driving force there holds no pressure gradient).
TEST(CaseValidation, HydrostaticDensityFilterNeedsAFilterAndAHeldBodyForce) {
  const std::string key = "fluid.density_filter_hydrostatic=true";
  const auto off = error_of(base, {key});
  EXPECT_NE(off.find("fluid.density_filter_hydrostatic"), std::string::npos) << off;
  EXPECT_NE(off.find("fluid.density_filter_every > 0"), std::string::npos) << off;
  const std::string every = "fluid.density_filter_every=20";
  const auto no_force = error_of(base, {key, every});
  EXPECT_NE(no_force.find("there is no body force"), std::string::npos) << no_force;
  const std::string gravity = "fluid.body_force=[0.0, -9.81]";
  const auto periodic = error_of(base, {key, every, gravity});
  EXPECT_NE(periodic.find("periodic in y"), std::string::npos) << periodic;
  EXPECT_EQ(error_of(base, {key, every, gravity, "domain.periodic_y=false"}), "");
}

// A CFL number that puts the particle lattice's fastest sound or shear wave outside the time
// integrator's stable range is refused, with the largest stable value for the scene's kernel:
// the cubic spline at h/dx = 1.3 allows 0.653 (acoustic) and 0.150 (viscous), the quintic at
// h/dx = 0.9 0.812 (acoustic). Measured: still water goes unstable at 0.7 with the cubic and
// between 0.8 and 0.9 with the quintic, Poiseuille flow at 0.16 (kernels/time_step.hpp).
TEST(CaseValidation, CflBeyondTheStableStepIsRefused) {
  const auto acoustic = error_of(
      ghostfsi::testing::replace_once(base, "t_end = 0.1", "t_end = 0.1\ncfl_acoustic = 0.7"));
  EXPECT_NE(acoustic.find("box.toml:"), std::string::npos) << acoustic;
  EXPECT_NE(acoustic.find("time.cfl_acoustic"), std::string::npos) << acoustic;
  EXPECT_NE(acoustic.find("use at most 0.653"), std::string::npos) << acoustic;
  EXPECT_EQ(error_of(base, {"time.cfl_acoustic=0.65"}), "");
  EXPECT_EQ(error_of(base, {"time.cfl_acoustic=0.8", "fluid.kernel=\"quintic_spline\"",
                            "fluid.h_over_dx=0.9"}),
            "");
  const auto viscous = error_of(base, {"time.cfl_viscous=0.16"});
  EXPECT_NE(viscous.find("time.cfl_viscous"), std::string::npos) << viscous;
  EXPECT_NE(viscous.find("use at most 0.15"), std::string::npos) << viscous;
  // Without viscosity there is no viscous step to bound.
  EXPECT_EQ(error_of(base, {"time.cfl_viscous=0.16", "fluid.nu=0.0"}), "");
}

// Choosing a displacement that is switched off would silently do nothing: it is refused.
TEST(CaseValidation, DeltaPlusDisplacementNeedsABeta) {
  const auto e = error_of(base, {"fluid.shifting=\"delta_plus\""});
  EXPECT_NE(e.find("fluid.shifting"), std::string::npos) << e;
  EXPECT_NE(e.find("shifting_beta > 0"), std::string::npos) << e;
  EXPECT_EQ(error_of(base, {"fluid.shifting=\"delta_plus\"", "fluid.shifting_beta=1.0"}), "");
}

// The difference form contains the tensile control; both at once is refused, not merged.
TEST(CaseValidation, PressureDifferenceAndTensileControlAreOneOrTheOther) {
  const auto e =
      error_of(base, {"fluid.pressure_term=\"difference\"", "fluid.tensile_control=true"});
  EXPECT_NE(e.find("fluid.tensile_control"), std::string::npos) << e;
  EXPECT_NE(e.find("drop one of the two keys"), std::string::npos) << e;
  EXPECT_EQ(error_of(base, {"fluid.pressure_term=\"difference\""}), "");
  const auto alone = error_of(base, {"fluid.sum_at_walls=true"});
  EXPECT_NE(alone.find("fluid.sum_at_walls"), std::string::npos) << alone;
  EXPECT_NE(alone.find("fluid.pressure_term = \"difference\""), std::string::npos) << alone;
  EXPECT_EQ(error_of(base, {"fluid.pressure_term=\"difference\"", "fluid.sum_at_walls=true"}), "");
  EXPECT_EQ(error_of(base, {"fluid.tensile_control=true", "fluid.sum_at_walls=true"}), "");
  EXPECT_NE(error_of(base, {"fluid.pressure_term=\"diff\""}).find("\"sum\", \"difference\""),
            std::string::npos);
}

TEST(CaseValidation, WrongTypeSaysWhatIsExpected) {
  const auto e = error_of(ghostfsi::testing::replace_once(base, "c0 = 10.0", "c0 = \"10 m/s\""));
  EXPECT_NE(e.find("fluid.c0"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
  EXPECT_NE(e.find("m/s"), std::string::npos) << e;
}

TEST(CaseValidation, SpacingLargerThanDomain) {
  const auto e = error_of(ghostfsi::testing::replace_once(base, "dx = 0.05", "dx = 2.0"));
  EXPECT_NE(e.find("box.toml:17:"), std::string::npos) << e;
  EXPECT_NE(e.find("is not smaller than the domain"), std::string::npos) << e;
}

TEST(CaseValidation, PeriodicBoxMustHoldWholeSpacings) {
  const auto e = error_of(ghostfsi::testing::replace_once(base, "dx = 0.05", "dx = 0.03"));
  EXPECT_NE(e.find("not a whole number of spacings"), std::string::npos) << e;
}

TEST(CaseValidation, UnstableForcedTimeStep) {
  // Acoustic limit: 0.25 h / c0 = 0.25 * 0.065 / 10 = 1.6e-3 s.
  const auto e =
      error_of(ghostfsi::testing::replace_once(base, "t_end = 0.1", "t_end = 0.1\ndt = 0.01"));
  EXPECT_NE(e.find("time.dt"), std::string::npos) << e;
  EXPECT_NE(e.find("unstable"), std::string::npos) << e;
  EXPECT_NE(e.find("acoustic 0.001625"), std::string::npos) << e;
  EXPECT_EQ(
      error_of(ghostfsi::testing::replace_once(base, "t_end = 0.1", "t_end = 0.1\ndt = 0.001")),
      "");
}

TEST(CaseValidation, EmptyFluidRegion) {
  std::string text = base;
  text += "\n[[fluid.region]]\nshape = \"circle\"\ncenter = [5.0, 5.0]\nradius = 0.1\n";
  const auto e2 = error_of(text);
  EXPECT_NE(e2.find("fluid.region[1]"), std::string::npos) << e2;
  EXPECT_NE(e2.find("holds no particle"), std::string::npos) << e2;
}

TEST(CaseValidation, NoRegionAtAll) {
  const std::string text(base);
  const auto e = error_of(text.substr(0, text.find("[[fluid.region]]")));
  EXPECT_NE(e.find("no [[fluid.region]]"), std::string::npos) << e;
}

TEST(CaseValidation, ChoiceListsTheAllowedValues) {
  const auto e = error_of(
      ghostfsi::testing::replace_once(base, "dx = 0.05", "dx = 0.05\nkernel = \"gaussian\""));
  EXPECT_NE(e.find("\"cubic_spline\", \"wendland_c2\""), std::string::npos) << e;
}

// h/dx is checked on the support it gives: 2h must cover 2-4 dx for the cubic spline, 3h for
// the quintic, so the quintic's 0.9 is allowed and the cubic's is not.
TEST(CaseValidation, SmoothingLengthRangeFollowsTheKernelsSupport) {
  EXPECT_EQ(error_of(base, {"fluid.kernel=\"quintic_spline\"", "fluid.h_over_dx=0.9"}), "");
  const auto cubic = error_of(base, {"fluid.h_over_dx=0.9"});
  EXPECT_NE(cubic.find("fluid.h_over_dx"), std::string::npos) << cubic;
  EXPECT_NE(cubic.find("[1, 2]"), std::string::npos) << cubic;
  const auto quintic = error_of(base, {"fluid.kernel=\"quintic_spline\"", "fluid.h_over_dx=1.5"});
  EXPECT_NE(quintic.find("[0.6667, 1.333]"), std::string::npos) << quintic;
  EXPECT_NE(quintic.find("quintic_spline"), std::string::npos) << quintic;
}

TEST(CaseValidation, OverridesApplyAndAreNamedInErrors) {
  EXPECT_EQ(error_of(base, {"fluid.dx=0.1", "time.t_end=0.5"}), "");
  const auto c =
      ghostfsi::load_case(ghostfsi::CaseDocument::from_text(base, "box.toml", {"fluid.dx=0.1"}));
  EXPECT_DOUBLE_EQ(c.fluid.dx, 0.1);
  const auto e = error_of(base, {"fluid.dxx=0.1"});
  EXPECT_NE(e.find("--set fluid.dxx"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'fluid.dx'"), std::string::npos) << e;
  const auto e2 = error_of(base, {"fluid.rho0=-1"});
  EXPECT_NE(e2.find("--set fluid.rho0"), std::string::npos) << e2;
  const auto e3 = error_of(base, {"nonsense"});
  EXPECT_NE(e3.find("expected section.key=value"), std::string::npos) << e3;
}

// NAME[INDEX] reaches entry INDEX of an array of tables, e.g. a body's mesh size.
TEST(CaseValidation, OverridesReachEntriesOfArraysOfTables) {
  const auto c = ghostfsi::load_case(ghostfsi::CaseDocument::from_text(
      base, "box.toml",
      {"fluid.region[0].initial=\"hydrostatic\"", "fluid.region[0].free_surface_y=0.75"}));
  EXPECT_DOUBLE_EQ(c.regions.at(0).free_surface_y, 0.75);
  const auto e = error_of(base, {"fluid.region[0].x_maxx=0.5"});
  EXPECT_NE(e.find("--set fluid.region[0].x_maxx"), std::string::npos) << e;
  const auto e2 = error_of(base, {"fluid.region[3].x_max=0.5"});
  EXPECT_NE(e2.find("has 1 entries ([0] to [0])"), std::string::npos) << e2;
  const auto e3 = error_of(base, {"fluid[0].dx=0.1"});
  EXPECT_NE(e3.find("not an array of tables"), std::string::npos) << e3;
  const auto e4 = error_of(base, {"fluid.region[x].x_max=0.5"});
  EXPECT_NE(e4.find("is not NAME[INDEX]"), std::string::npos) << e4;
}

TEST(CaseValidation, SyntaxErrorHasLine) {
  const auto e =
      error_of(ghostfsi::testing::replace_once(base, "rho0 = 1000.0", "rho0 = = 1000.0"));
  EXPECT_NE(e.find("box.toml:14:"), std::string::npos) << e;
  EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << e;
}

TEST(CaseValidation, RegionLatticeIsAChoice) {
  const auto e = error_of(std::string(base) + "lattice = \"rotated\"\n");  // in the region
  EXPECT_NE(e.find("fluid.region[0].lattice"), std::string::npos) << e;
  EXPECT_NE(e.find("\"shape\""), std::string::npos) << e;
}

// [analysis.poiseuille]'s channel frame: a typed angle and origin, and a non-empty window.
TEST(CaseValidation, PoiseuilleWindowMustBeNonEmpty) {
  const std::string a =
      std::string(base) + "[analysis.poiseuille]\nwidth = 1.0\nt_transient = 0.05\n";
  EXPECT_EQ(error_of(a + "angle = 30.0\norigin = [0.0, 0.0]\nx_from = 0.2\nx_to = 0.8\n"), "");
  auto e = error_of(a + "x_from = 0.8\nx_to = 0.2\n");
  EXPECT_NE(e.find("analysis.poiseuille.x_to"), std::string::npos) << e;
  EXPECT_NE(e.find("non-empty"), std::string::npos) << e;
  e = error_of(a + "angle = \"30\"\n");
  EXPECT_NE(e.find("analysis.poiseuille.angle"), std::string::npos) << e;
  EXPECT_NE(e.find("degrees"), std::string::npos) << e;
  e = error_of(a + "origin = [0.0]\n");
  EXPECT_NE(e.find("analysis.poiseuille.origin"), std::string::npos) << e;
}

// The series solution is for a body force along the plates; one across them is a wrong angle.
TEST(CaseValidation, PoiseuilleBodyForceMustLieAlongThePlates) {
  const std::string a =
      ghostfsi::testing::replace_once(base, "nu = 1e-3", "nu = 1e-3\nbody_force = [1.0, 0.0]") +
      "[analysis.poiseuille]\nwidth = 1.0\nt_transient = 0.05\n";
  EXPECT_EQ(error_of(a), "");
  const auto e = error_of(a + "angle = 30.0\n");
  EXPECT_NE(e.find("analysis.poiseuille.angle"), std::string::npos) << e;
  EXPECT_NE(e.find("across"), std::string::npos) << e;
}

// A background pressure with a pressure outlet drained the airfoil's channel (src/case/case.cpp):
// refused, naming both keys.
TEST(CaseValidation, OutletRefusesABackgroundPressure) {
  const std::string file = std::string(GHOSTFSI_SOURCE_DIR) + "/cases/open_channel.toml";
  EXPECT_NO_THROW(ghostfsi::load_case_file(file, {"fluid.p0=0"}));
  try {
    ghostfsi::load_case_file(file, {"fluid.p0=10"});
    ADD_FAILURE() << "fluid.p0 = 10 with an [outlet] was accepted";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("fluid.p0 = 0"), std::string::npos) << m;
    EXPECT_NE(m.find("outlet"), std::string::npos) << m;
  }
}

// Every case file shipped in cases/, so a new one is checked without being listed here.
TEST(CaseValidation, RepositoryCasesAreValid) {
  int n = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(GHOSTFSI_SOURCE_DIR) + "/cases")) {
    if (entry.path().extension() != ".toml") continue;
    EXPECT_NO_THROW(ghostfsi::load_case_file(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 18);  // the cases of issues 2 to 6 and the shear layers
}

}  // namespace
