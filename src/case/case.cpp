#include "case/case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "case/reader.hpp"
#include "fem/structure_case.hpp"
#include "geometry/naca.hpp"
#include "ghostfsi/kernels/lattice_spectrum.hpp"
#include "ghostfsi/kernels/time_step.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "sph/fluid_model.hpp"
#include "sph/kernel_dispatch.hpp"

namespace ghostfsi {

double FluidSpec::support_radius() const {
  return sph::support_radius(kernel, h());
}

namespace {

constexpr double deg = M_PI / 180.0;

DomainSpec parse_domain(const Table& root) {
  const Table t = root.required_table("domain", "the box that holds the fluid, in m");
  DomainSpec d;
  d.x_min = t.number("x_min", "left edge of the domain, m");
  d.x_max = t.number("x_max", "right edge of the domain, m");
  d.y_min = t.number("y_min", "bottom edge of the domain, m");
  d.y_max = t.number("y_max", "top edge of the domain, m");
  d.periodic_x = t.boolean_or("periodic_x", false, "periodic in x");
  d.periodic_y = t.boolean_or("periodic_y", false, "periodic in y");
  if (!(d.x_max > d.x_min))
    t.fail("x_max", fmt::format("must be greater than x_min = {}", d.x_min));
  if (!(d.y_max > d.y_min))
    t.fail("y_max", fmt::format("must be greater than y_min = {}", d.y_min));
  return d;
}

// Either c0 directly, or [fluid.sound_speed] with the rule (11).
void parse_sound_speed(const Table& t, FluidSpec& f) {
  const auto rule = t.table("sound_speed");
  if (t.has("c0") && rule) {
    t.fail("c0", "give either fluid.c0 or a [fluid.sound_speed] rule, not both");
  }
  if (!rule) {
    f.c0 = t.positive("c0", "artificial sound speed in m/s; or a [fluid.sound_speed] table");
    f.c0_origin = "given";
    return;
  }
  const double phi = rule->positive_or("phi", 1.0, "problem factor phi of (11)");
  const double delta = rule->positive_or("delta", 0.01, "relative density variation delta of (11)");
  const double v_max = rule->positive("v_max", "largest expected fluid speed, m/s");
  const double L0 = rule->positive("L0", "characteristic length, m");
  const double fb = std::hypot(f.body_force[0], f.body_force[1]);
  f.c0 = kernels::sound_speed_morris(phi, delta, v_max, f.nu, L0, fb);
  f.c0_origin = fmt::format("rule (11): phi={}, delta={}, v_max={}, L0={}", phi, delta, v_max, L0);
}

FluidSpec parse_fluid(const Table& root, const DomainSpec& d) {
  const Table t = root.required_table("fluid", "fluid properties and SPH parameters");
  FluidSpec f;
  f.rho0 = t.number("rho0", "reference density, kg/m^3");
  if (!(f.rho0 > 0.0))
    t.fail("rho0", fmt::format("density must be positive (kg/m^3), got {}", f.rho0));
  f.nu = t.non_negative_or("nu", 0.0, "kinematic viscosity, m^2/s");
  f.body_force = t.vec2_or("body_force", {0.0, 0.0}, "body force per unit mass [fx, fy], m/s^2");
  parse_sound_speed(t, f);
  f.p0 = t.number_or("p0", 0.0, "background pressure of the EOS (10), Pa");
  f.alpha_pi = t.non_negative_or("alpha_pi", 0.0, "artificial viscosity alpha of (8)");
  f.dx = t.number("dx", "particle spacing, m");
  if (!(f.dx > 0.0))
    t.fail("dx", fmt::format("particle spacing must be positive (m), got {}", f.dx));
  const double lx = d.x_max - d.x_min;
  const double ly = d.y_max - d.y_min;
  if (f.dx >= lx || f.dx >= ly) {
    t.fail("dx", fmt::format("particle spacing {} m is not smaller than the domain ({} m x {} m); "
                             "use a dx of at most a tenth of the smaller side",
                             f.dx, lx, ly));
  }
  const std::string kernel =
      t.choice("kernel", "cubic_spline", {"cubic_spline", "wendland_c2", "quintic_spline"},
               "smoothing kernel");
  f.kernel = kernel == "cubic_spline"     ? KernelKind::cubic_spline
             : kernel == "quintic_spline" ? KernelKind::quintic_spline
                                          : KernelKind::wendland_c2;
  f.h_over_dx = t.number_or("h_over_dx", 1.3, "smoothing length over particle spacing");
  // The support must reach 2-4 particle spacings: fewer neighbours do not make a gradient, more
  // only cost. That is h/dx in [1, 2] for the kernels of support 2h, [2/3, 4/3] for the quintic.
  const double support_over_h = sph::support_radius(f.kernel, 1.0);
  if (f.h_over_dx * support_over_h < 2.0 - 1e-12 || f.h_over_dx * support_over_h > 4.0 + 1e-12) {
    const char* usual = f.kernel == KernelKind::quintic_spline ? "0.86-0.93 or 1.2-1.3"
                        : f.kernel == KernelKind::wendland_c2  ? "1.98-2.0"
                                                               : "1.2-1.33";
    t.fail("h_over_dx",
           fmt::format("must lie in [{:.4g}, {:.4g}] with kernel = \"{}\" (its support {}h must "
                       "cover 2-4 dx; usual: {}), got {}",
                       2.0 / support_over_h, 4.0 / support_over_h, kernel, support_over_h, usual,
                       f.h_over_dx));
  }
  const auto every =
      t.integer_or("density_filter_every", 0, "steps between density corrections (14)");
  if (every < 0) t.fail("density_filter_every", "must be 0 (never) or a positive number of steps");
  f.density_filter_every = static_cast<int>(every);
  f.density_filter_hydrostatic =
      t.boolean_or("density_filter_hydrostatic", false,
                   "density correction (14) of the departure from the hydrostatic state");
  if (f.density_filter_hydrostatic) {
    if (f.density_filter_every == 0) {
      t.fail("density_filter_hydrostatic",
             "changes the density correction (14), which is off: set "
             "fluid.density_filter_every > 0 or drop this key");
    }
    if (f.body_force[0] == 0.0 && f.body_force[1] == 0.0) {
      t.fail("density_filter_hydrostatic",
             "takes the hydrostatic state under fluid.body_force out of (14), and there is no "
             "body force: drop this key");
    }
    // Along a periodic direction no pressure gradient can balance the force: it drives a flow
    // that friction holds (Poiseuille), and the fluid's density stays uniform along it.
    for (int a = 0; a < 2; ++a) {
      if ((a == 0 ? d.periodic_x : d.periodic_y) && f.body_force[a] != 0.0) {
        t.fail("density_filter_hydrostatic",
               fmt::format("the domain is periodic in {0} and fluid.body_force drives along it "
                           "({1} m/s^2), where no hydrostatic gradient can form: drop this key",
                           a == 0 ? "x" : "y", f.body_force[a]));
      }
    }
  }
  f.shifting_beta =
      t.non_negative_or("shifting_beta", 0.0, "beta of the particle displacement (12)");
  f.shifting_delta_plus =
      t.choice("shifting", "xu", {"xu", "delta_plus"},
               "particle displacement: (12) of Xu et al., or delta+-SPH's (Sun et al. 2017)") ==
      "delta_plus";
  if (f.shifting_delta_plus && f.shifting_beta <= 0.0) {
    t.fail("shifting",
           "chooses the displacement, which is off: set fluid.shifting_beta > 0 (1 is "
           "Sun et al.'s strength) or drop this key");
  }
  f.shifting_velocity_correction =
      t.boolean_or("shifting_velocity_correction", false,
                   "velocity of the displaced particle corrected by (grad v) dr");
  if (f.shifting_velocity_correction && f.shifting_beta <= 0.0) {
    t.fail("shifting_velocity_correction",
           "corrects the displacement (12), which is off: set fluid.shifting_beta > 0 or drop "
           "this key");
  }
  f.tensile_control = t.boolean_or(
      "tensile_control", false, "pressure term (7) as a difference where p < 0 (Sun et al. 2018)");
  f.pressure_difference =
      t.choice("pressure_term", "sum", {"sum", "difference"},
               "pressure term of (7): the paper's sum p_i/rho_i^2 + p_j/rho_j^2, or the "
               "difference p_j/rho_j^2 - p_i/rho_i^2") == "difference";
  if (f.pressure_difference && f.tensile_control) {
    t.fail("tensile_control",
           "is contained in fluid.pressure_term = \"difference\", which takes p_j - p_i at "
           "every pressure; drop one of the two keys");
  }
  f.pressure_sum_at_walls = t.boolean_or(
      "sum_at_walls", false,
      "the sum of (7) kept for particles whose support reaches a wall, under a difference form");
  if (f.pressure_sum_at_walls && !f.pressure_difference && !f.tensile_control) {
    t.fail("sum_at_walls",
           "keeps the sum of (7) near walls under a difference form, and none is on: set "
           "fluid.pressure_term = \"difference\" or fluid.tensile_control = true, or drop this "
           "key");
  }
  // A periodic box must hold a whole number of particle spacings or the lattice will not tile.
  auto check_tiles = [&](double len, const char* axis) {
    const double n = len / f.dx;
    if (std::abs(n - std::round(n)) > 1e-6 * n) {
      t.fail("dx", fmt::format("the domain is periodic in {} but its length {} m is not a whole "
                               "number of spacings ({:.6g}); choose dx = {} / N",
                               axis, len, n, len));
    }
  };
  if (d.periodic_x) check_tiles(lx, "x");
  if (d.periodic_y) check_tiles(ly, "y");
  return f;
}

// x rounded down to three significant digits: the largest value a message may suggest.
double floor_to_3_digits(double x) {
  const double unit = std::pow(10.0, std::floor(std::log10(x)) - 2.0);
  return std::floor(x / unit) * unit;
}

// The CFL numbers must keep the particle lattice's fastest sound and shear waves inside the
// time integrator's stable range (kernels/time_step.hpp): the acoustic step C h / c gives the
// fastest sound wave omega_max dt = C h max|S|, the viscous step C h^2 / nu gives the fastest
// shear wave lambda_max dt = C h^2 max L (kernels/lattice_spectrum.hpp).
void check_cfl_stability(const Table& root, const Case& c) {
  const FluidSpec& f = c.fluid;
  const sph::FluidModel model = sph::make_fluid_model(f);  // eta^2 of (9) as the passes take it
  const double h = model.h;
  const kernels::LatticeRates rates = sph::with_kernel(
      f.kernel, h, [&](const auto& k) { return kernels::lattice_rates(k, f.dx, model.eta2); });
  const Table t = root.required_table("time", "end time and time-step control");
  const char* kernel = sph::kernel_name(f.kernel);
  const double acoustic_max = kernels::kAcousticStepBound / (h * rates.acoustic);
  if (c.time.cfl_acoustic > acoustic_max) {
    t.fail("cfl_acoustic",
           fmt::format("{:.4g} is beyond the stable step: with the {} kernel at h/dx = {:.4g} the "
                       "particle lattice's fastest sound wave (omega = {:.4g} c/h) would take "
                       "omega dt = {:.3g} per step, and the time integrator allows {:.3g} (its "
                       "stable range less a margin for disorder and walls); use at most {:.3g}",
                       c.time.cfl_acoustic, kernel, f.h_over_dx, h * rates.acoustic,
                       c.time.cfl_acoustic * h * rates.acoustic, kernels::kAcousticStepBound,
                       floor_to_3_digits(acoustic_max)));
  }
  const double viscous_max = kernels::kViscousStepBound / (h * h * rates.viscous);
  if (f.nu > 0.0 && c.time.cfl_viscous > viscous_max) {
    t.fail("cfl_viscous",
           fmt::format("{:.4g} is beyond the stable step: with the {} kernel at h/dx = {:.4g} the "
                       "viscous term (9) damps the particle lattice's fastest shear wave at "
                       "lambda = {:.4g} nu/h^2, which would take lambda dt = {:.3g} per step, and "
                       "the time integrator allows {:.3g} (its stable range less a margin for "
                       "disorder and walls); use at most {:.3g}",
                       c.time.cfl_viscous, kernel, f.h_over_dx, h * h * rates.viscous,
                       c.time.cfl_viscous * h * h * rates.viscous, kernels::kViscousStepBound,
                       floor_to_3_digits(viscous_max)));
  }
}

TimeSpec parse_time(const Table& root) {
  const Table t = root.required_table("time", "end time and time-step control");
  TimeSpec s;
  s.t_end = t.positive("t_end", "simulated end time, s");
  s.cfl_acoustic = t.positive_or("cfl_acoustic", 0.25, "acoustic CFL number");
  s.cfl_viscous = t.positive_or("cfl_viscous", 0.125, "viscous CFL number");
  s.cfl_force = t.positive_or("cfl_force", 0.25, "force CFL number");
  s.dt_max = t.positive_or("dt_max", 1.0, "largest time step, s");
  if (t.has("dt")) s.dt_fixed = t.positive("dt", "fixed time step, s");
  return s;
}

OutputSpec parse_output(const Table& root, const std::string& name) {
  OutputSpec o;
  o.dir = "out/" + name;
  const auto t = root.table("output");
  if (!t) return o;
  o.dir = t->string_or("dir", o.dir, "output directory");
  o.fields_every =
      t->non_negative_or("fields_every", 0.0, "simulated seconds between field outputs");
  o.probes_every =
      t->non_negative_or("probes_every", 0.0, "simulated seconds between probe samples");
  o.checkpoint_every =
      t->non_negative_or("checkpoint_every", 0.0, "simulated seconds between checkpoints");
  return o;
}

ParallelSpec parse_parallel(const Table& root) {
  ParallelSpec p;
  const auto t = root.table("parallel");
  if (!t) return p;
  p.rebalance_imbalance = t->non_negative_or(
      "rebalance_imbalance", p.rebalance_imbalance,
      "largest rank's cost over the mean, minus 1, that re-cuts the slabs (0: never)");
  p.near_wall_weight = t->positive_or(
      "near_wall_weight", p.near_wall_weight,
      "cost of a fluid particle near a wall in units of one away from walls, for the slab cuts");
  return p;
}

// The shape as written and the rotation/translation that places it.
struct PlacedShape {
  geometry::Shape base;
  double angle = 0.0;  // rad
  geometry::Point pivot{0.0, 0.0}, shift{0.0, 0.0};
  [[nodiscard]] geometry::Shape placed() const {
    return geometry::transformed(base, angle, pivot, shift);
  }
};

PlacedShape parse_placed_shape(const Table& t) {
  const std::string kind =
      t.choice("shape", "", {"rectangle", "circle", "polygon", "naca"}, "shape of the region");
  geometry::Shape s;
  if (kind == "naca") {
    // The same keys as the body mesh "naca" give the same polygon as its wetted surface.
    const auto g = fem::parse_naca_geometry(t);
    const double clearance =
        t.non_negative_or("clearance", 0.0, "margin grown around the profile, m");
    try {
      s = geometry::naca_shape(g, clearance);
    } catch (const std::invalid_argument& e) {
      t.fail("shape", e.what());
    }
  } else if (kind == "rectangle") {
    if (t.has("center")) {
      const auto c = t.vec2("center", "rectangle centre [x, y], m");
      const auto sz = t.vec2("size", "rectangle size [width, height], m");
      if (!(sz[0] > 0.0 && sz[1] > 0.0)) t.fail("size", "width and height must be positive");
      s = geometry::make_rectangle(c[0] - sz[0] / 2, c[1] - sz[1] / 2, c[0] + sz[0] / 2,
                                   c[1] + sz[1] / 2);
    } else {
      const double x0 = t.number("x_min", "left edge, m");
      const double x1 = t.number("x_max", "right edge, m");
      const double y0 = t.number("y_min", "bottom edge, m");
      const double y1 = t.number("y_max", "top edge, m");
      if (!(x1 > x0)) t.fail("x_max", "must be greater than x_min");
      if (!(y1 > y0)) t.fail("y_max", "must be greater than y_min");
      s = geometry::make_rectangle(x0, y0, x1, y1);
    }
  } else if (kind == "circle") {
    s = geometry::make_circle(t.vec2("center", "circle centre [x, y], m"),
                              t.positive("radius", "circle radius, m"));
  } else {
    const auto pts = t.points("points", "polygon vertices [[x, y], ...], m");
    if (pts.size() < 3) t.fail("points", "a polygon needs at least three vertices");
    s = geometry::make_polygon(pts);
    if (!(std::abs(s.area()) > 0.0)) t.fail("points", "the polygon has zero area");
  }
  const double angle = t.number_or("angle_deg", 0.0, "rotation, degrees counter-clockwise");
  const auto box = s.bounding_box();
  const auto pivot =
      t.vec2_or("pivot", {0.5 * (box.x_min + box.x_max), 0.5 * (box.y_min + box.y_max)},
                "rotation pivot [x, y], m");
  const auto shift = t.vec2_or("translate", {0.0, 0.0}, "translation [dx, dy], m");
  return {s, angle * deg, pivot, shift};
}

geometry::Shape parse_shape(const Table& t) {
  return parse_placed_shape(t).placed();
}

FluidRegionSpec parse_region(const Table& t, const std::string& label) {
  FluidRegionSpec r;
  r.label = label;
  const PlacedShape placed = parse_placed_shape(t);
  r.shape = placed.placed();
  r.own_lattice = t.choice("lattice", "domain", {"domain", "shape"},
                           "particle lattice: the domain's axis-aligned one, or the shape's own, "
                           "rotated and translated with it") == "shape";
  r.lattice_base = placed.base;
  r.lattice_angle = placed.angle;
  r.lattice_pivot = placed.pivot;
  r.lattice_shift = placed.shift;
  for (const auto& ex : t.tables("exclude")) r.exclude.push_back(parse_shape(ex));
  const std::string ic =
      t.choice("initial", "rest", {"rest", "uniform", "taylor_green", "hydrostatic"},
               "initial state of the region");
  if (ic == "uniform") {
    r.initial = InitialField::uniform;
    r.velocity = t.vec2("velocity", "initial velocity [u, v], m/s");
  } else if (ic == "taylor_green") {
    r.initial = InitialField::taylor_green;
    r.U = t.positive("U", "Taylor-Green velocity amplitude, m/s");
    r.wavelength = t.positive_or("wavelength", 1.0, "period of the vortex array, m");
  } else if (ic == "hydrostatic") {
    r.initial = InitialField::hydrostatic;
    r.free_surface_y = t.number("free_surface_y", "height of the free surface, m");
    r.lattice_equilibrium =
        t.boolean_or("lattice_equilibrium", false,
                     "start at the square lattice's own hydrostatic equilibrium, dp/dy = -rho g / "
                     "M1'_xx with the fluid's density, instead of p = rho0 g (H - y), so that the "
                     "interior does not settle and ring");
  }
  return r;
}

// [inlet] and [outlet]: open boundaries normal to x, with their buffers inside the domain.
void parse_open_boundaries(const Table& root, Case& c) {
  const auto in = root.table("inlet");
  const auto out = root.table("outlet");
  if ((in || out) && !c.has_fluid) {
    (in ? *in : *out).fail("x", "an open boundary needs a [fluid]");
  }
  const double dx = c.fluid.dx;
  const double support = c.fluid.support_radius();
  auto common = [&](const Table& t, double& x, double& y0, double& y1, int& layers) {
    x = t.number("x", "x of the boundary plane, m");
    y0 = t.number("y_min", "lower end of the opening, m");
    y1 = t.number("y_max", "upper end of the opening, m");
    if (y1 <= y0) t.fail("y_max", fmt::format("must exceed y_min = {} m", y0));
    if (y0 < c.domain.y_min || y1 > c.domain.y_max) {
      t.fail("y_min", fmt::format("the opening [{}, {}] m leaves the domain's y range [{}, {}] m",
                                  y0, y1, c.domain.y_min, c.domain.y_max));
    }
    const auto n = t.integer_or("layers", 4, "particle columns in the buffer");
    // The buffer must fill the support of the fluid particles next to the plane.
    if (static_cast<double>(n) * dx < support - 1e-12 * dx) {
      t.fail("layers",
             fmt::format("{} columns of dx = {} m are thinner than the kernel support "
                         "{} m; use at least {}",
                         n, dx, support, static_cast<int>(std::ceil(support / dx - 1e-9))));
    }
    layers = static_cast<int>(n);
    if (c.domain.periodic_x) t.fail("x", "an open boundary in x needs a domain not periodic in x");
  };
  if (in) {
    InletSpec s;
    common(*in, s.x, s.y_min, s.y_max, s.layers);
    // One column of room beyond the buffer: particles are removed at the end of a step and
    // must still be inside the grid when they are binned during it.
    const double in_end = s.x - (s.layers + 1) * dx;
    if (in_end < c.domain.x_min - 1e-9 * dx) {
      in->fail("x", fmt::format("the buffer [{}, {}] m with one column of room needs "
                                "domain.x_min <= {} m; it is {} m",
                                s.x - s.layers * dx, s.x, in_end, c.domain.x_min));
    }
    s.profile = in->choice("profile", "parabolic", {"parabolic", "uniform"},
                           "inflow profile: parabolic (35) or uniform") == "parabolic"
                    ? InletProfile::parabolic
                    : InletProfile::uniform;
    s.mean_velocity = in->positive("mean_velocity", "mean inflow velocity U-bar, m/s");
    s.ramp_time = in->non_negative_or("ramp_time", 0.0, "start-up ramp T of (36), s; 0 = none");
    const double peak =
        s.profile == InletProfile::parabolic ? 1.5 * s.mean_velocity : s.mean_velocity;
    // Weak compressibility holds the density error near Ma^2 (Monaghan 1994): c0 >= 10 u_max.
    if (c.fluid.c0 < 10.0 * peak) {
      in->fail("mean_velocity",
               fmt::format("the peak inflow {:.4g} m/s needs fluid.c0 >= 10 x {:.4g} = {:.4g} m/s "
                           "for a density error below 1 %; fluid.c0 is {:.4g} m/s",
                           peak, peak, 10.0 * peak, c.fluid.c0));
    }
    c.inlet = s;
  }
  if (out) {
    OutletSpec s;
    common(*out, s.x, s.y_min, s.y_max, s.layers);
    const double out_end = s.x + (s.layers + 1) * dx;
    if (out_end > c.domain.x_max + 1e-9 * dx) {
      out->fail("x", fmt::format("the buffer [{}, {}] m with one column of room needs "
                                 "domain.x_max >= {} m; it is {} m",
                                 s.x, s.x + s.layers * dx, out_end, c.domain.x_max));
    }
    if (c.inlet && s.x <= c.inlet->x)
      out->fail("x", fmt::format("must lie downstream of inlet.x = {} m", c.inlet->x));
    s.pressure = out->number_or("pressure", 0.0, "outlet pressure, Pa");
    if (c.fluid.p0 != 0.0) {
      // Measured on the airfoil at dx = 0.05 (18 Dec): with p0 = 25 and 100 Pa and the outlet at
      // p0, the inlet's pressure settled at 22 and 47 Pa, below the outlet's, the mean velocity
      // upstream of the body (x = 3 m) was 3 % and 9 % RMS off the reference's, and cl fell from
      // 0.785 to 0.71 and 0.59. Probably because the symmetric pressure term (7) acts on the
      // absolute pressure and the open buffers' cut supports do not balance it. A buffer moved
      // with the fluid upstream of it instead (tried later on 18 Dec) does not save p0 either: in
      // the open channel at p0 = 2.5 rho U^2 the Poiseuille pressure drop vanished and the
      // centre speed fell 7 % along the channel, and CFD3 at p0 = 8 000 Pa filled up by 14 %
      // until a particle went through a wall (README, "Why CFD3 does not shed").
      out->fail("pressure",
                fmt::format("an [outlet] needs fluid.p0 = 0 (it is {} Pa): with a background "
                            "pressure the open buffers drain or fill the channel; set "
                            "fluid.p0 = 0 and give the outlet's pressure here",
                            c.fluid.p0));
    }
    c.outlet = s;
  }
  if (c.inlet || c.outlet) {
    const auto a = root.table("analysis");
    c.flux_t_from = 0.5 * c.time.t_end;
    if (a && a->has("flux_t_from")) {
      c.flux_t_from = a->non_negative_or("flux_t_from", 0.0, "start of the mass-flux average, s");
      if (c.flux_t_from >= c.time.t_end) a->fail("flux_t_from", "must lie before time.t_end");
    }
  }
}

// [[force]]: forces of the fluid on groups of bodies, as probes.csv time series.
void parse_forces(const Table& root, Case& c) {
  for (const auto& f : root.tables("force")) {
    ForceSpec s;
    s.name = f.string("name", "column prefix in probes.csv, e.g. obstacle");
    s.bodies = f.strings("bodies", "structure bodies whose segment forces are summed");
    if (s.bodies.empty()) f.fail("bodies", "name at least one body");
    for (const auto& b : s.bodies) {
      bool known = false;
      if (c.structure) {
        for (const auto& sb : c.structure->bodies) known = known || (sb.name == b && sb.wetted);
      }
      if (!known) f.fail("bodies", fmt::format("'{}' is not a wetted [[structure.body]]", b));
    }
    if (const auto co = f.table("coefficient")) {
      const double rho = co->positive("density", "reference density rho, kg/m^3");
      const double u = co->positive("velocity", "reference velocity U, m/s");
      const double l = co->positive("length", "reference length L (the chord), m");
      s.coefficient_scale = 2.0 / (rho * u * u * l);
    }
    for (const auto& q : c.forces) {
      if (q.name == s.name) f.fail("name", fmt::format("force name '{}' is used twice", s.name));
    }
    c.forces.push_back(s);
  }
}

}  // namespace

Case load_case(const CaseDocument& doc) {
  const Table root = doc.root();
  Case c;
  c.file = doc.file();
  const Table meta = root.required_table("case", "name and description of the case");
  c.name = meta.string("name", "short case name, used for the output folder");
  (void)meta.string_or("description", "", "free text");
  c.time = parse_time(root);
  c.output = parse_output(root, c.name);
  c.parallel = parse_parallel(root);
  c.has_fluid = root.has("fluid");
  if (const auto st = root.table("structure")) c.structure = fem::parse_structure(*st);
  if (!c.has_fluid && !c.structure) {
    throw CaseError(
        fmt::format("{}: the case has neither a [fluid] nor a [structure] section; "
                    "add at least one",
                    c.file));
  }
  if (c.has_fluid) {
    c.domain = parse_domain(root);
    c.fluid = parse_fluid(root, c.domain);
    const Table fluid = root.required_table("fluid", "");
    const auto regions = fluid.tables("region");
    if (regions.empty()) {
      throw CaseError(
          fmt::format("{}: no [[fluid.region]] is given; add at least one region to "
                      "fill with particles",
                      c.file));
    }
    for (std::size_t i = 0; i < regions.size(); ++i) {
      c.regions.push_back(parse_region(regions[i], fmt::format("fluid.region[{}]", i)));
    }
  }
  if (const auto b = root.table("boundary")) {
    const std::string m = b->choice("method", "ghost", {"ghost", "mirror"},
                                    "wall boundary method: the paper's ghost particles or the "
                                    "mirror particles of Yildiz et al. (2009)");
    c.boundary.method = m == "ghost" ? BoundaryMethod::ghost : BoundaryMethod::mirror;
    c.boundary.ghost_area_ratio =
        b->positive_or("ghost_area_ratio", 0.1, "largest ghost area over the particle area");
    if (c.boundary.ghost_area_ratio < 0.01 || c.boundary.ghost_area_ratio > 1.0) {
      b->fail("ghost_area_ratio", "must lie in [0.01, 1] (the paper uses 0.1)");
    }
    c.boundary.takeda_beta_max =
        b->number_or("takeda_beta_max", 3.0, "bound of 1 + d2/d1 in the no-slip velocity (25)");
    if (c.boundary.takeda_beta_max < 1.0) b->fail("takeda_beta_max", "must be at least 1");
    const std::string gp = b->choice(
        "ghost_pressure", "symmetric", {"symmetric", "consistent", "calibrated"},
        "pressure term of the ghosts: the paper's symmetric (26), consistent, or calibrated");
    c.boundary.consistent_pressure = gp == "consistent";
    c.boundary.calibrated_pressure = gp == "calibrated";
    if (gp != "symmetric" && (c.fluid.tensile_control || c.fluid.pressure_difference)) {
      // Both rewrite the boundary particles' pressure term; together they would count it twice.
      b->fail("ghost_pressure",
              fmt::format("\"{}\" cannot be combined with fluid.tensile_control = true or "
                          "a difference form of fluid.pressure_term; use \"symmetric\" or the "
                          "sum of (7)",
                          gp));
    }
    if (gp != "symmetric" && c.boundary.method == BoundaryMethod::mirror) {
      b->fail("ghost_pressure", fmt::format("\"{}\" is a form of the ghosts' term and has no "
                                            "effect with method = \"mirror\"; leave it out",
                                            gp));
    }
    c.boundary.wall_acceleration = b->boolean_or(
        "wall_acceleration", true,
        "ghost pressure with the wall's acceleration as well as gravity (false: the paper's (29))");
    const auto steps = b->integer_or("wall_acceleration_steps", 16,
                                     "steps a deformable wall's acceleration is averaged over");
    if (steps < 1) {
      b->fail("wall_acceleration_steps",
              "must be at least 1 (1: the raw acceleration, unstable for the FSI2 bar)");
    }
    c.boundary.wall_acceleration_steps = static_cast<int>(steps);
    c.boundary.join_straight_runs = b->boolean_or(
        "join_straight_runs", false,
        "make the ghosts of a rigid body's straight runs of segments as one piece each");
    if (c.boundary.join_straight_runs && c.boundary.method == BoundaryMethod::mirror) {
      b->fail("join_straight_runs",
              "applies to the ghost particles and has no effect with method = \"mirror\"; "
              "leave it out");
    }
    if (b->has("free_slip")) {
      for (const auto& body : b->strings("free_slip", "bodies with free-slip walls")) {
        bool known = false;
        if (c.structure) {
          for (const auto& sb : c.structure->bodies) known = known || sb.name == body;
        }
        if (!known) b->fail("free_slip", fmt::format("no [[structure.body]] is named '{}'", body));
        c.boundary.free_slip.push_back(body);
      }
    }
  }
  for (const auto& p : root.tables("probe")) {
    ProbeSpec s;
    s.name = p.string("name", "probe name, a column prefix in probes.csv");
    s.body = p.string_or("body", "", "structure body whose material point this is");
    s.x = p.number("x", s.body.empty() ? "probe x, m" : "x of the point in the undeformed body, m");
    s.y = p.number("y", s.body.empty() ? "probe y, m" : "y of the point in the undeformed body, m");
    if (s.body.empty() && !c.has_fluid) {
      p.fail("name",
             "a probe without 'body' samples the fluid, but the case has no [fluid]; "
             "add body = \"NAME\" to follow a structure point");
    }
    if (!s.body.empty() && !c.structure) {
      p.fail("body", "names a structure body, but the case has no [structure]");
    }
    for (const auto& q : c.probes) {
      if (q.name == s.name) p.fail("name", fmt::format("probe name '{}' is used twice", s.name));
    }
    c.probes.push_back(s);
  }
  parse_open_boundaries(root, c);
  parse_forces(root, c);
  if (const auto analysis = root.table("analysis")) {
    if (const auto tg = analysis->table("taylor_green")) {
      TaylorGreenAnalysisSpec s;
      s.U = tg->positive("U", "velocity amplitude of the analytic field, m/s");
      s.wavelength = tg->positive_or("wavelength", 1.0, "period of the vortex array, m");
      c.taylor_green = s;
    }
    if (const auto sw = analysis->table("still_water")) {
      StillWaterAnalysisSpec a;
      a.free_surface_y = sw->number("free_surface_y", "height H of the hydrostatic reference, m");
      a.x_line = sw->number("x_line", "x of the vertical line the profile is taken on, m");
      c.still_water = a;
    }
    if (const auto mo = analysis->table("moments")) {
      MomentsAnalysisSpec a;
      if (const auto line = mo->table("line")) {
        a.line_x = line->number("x", "x of the vertical line, m");
        a.y_from = line->number("y_from", "lower end of the line, m");
        a.y_to = line->number("y_to", "upper end of the line, m");
        const auto n = line->integer("points", "number of points on the line");
        if (n < 2) line->fail("points", "needs at least 2 points");
        a.points = static_cast<int>(n);
      }
      if (mo->has("point")) a.point = mo->vec2("point", "point sampled over time [x, y], m");
      if (!c.has_fluid) mo->fail("point", "kernel moments need a [fluid]");
      c.moments = a;
    }
    for (const char* flow : {"poiseuille", "couette"}) {
      const auto pa = analysis->table(flow);
      if (!pa) continue;
      PoiseuilleAnalysisSpec a;
      if (std::string(flow) == "couette") {
        a.wall_velocity = pa->positive("wall_velocity", "velocity of the upper plate, m/s");
      }
      a.y0 = pa->number_or("y0", 0.0, "lower plate, m");
      a.width = pa->positive("width", "plate spacing L, m");
      a.t_transient = pa->positive("t_transient", "time of the transient comparison, s");
      if (a.t_transient > c.time.t_end) {
        pa->fail("t_transient", fmt::format("lies after time.t_end = {} s", c.time.t_end));
      }
      a.angle = deg * pa->number_or("angle", 0.0,
                                    "direction of the plates from the x axis, degrees "
                                    "counter-clockwise");
      a.origin = pa->vec2_or("origin", {0.0, 0.0},
                             "origin [x, y] of the channel frame, m (a point of the lower "
                             "plate's line when y0 = 0)");
      a.x_from = pa->number_or("x_from", -HUGE_VAL,
                               "start of the measurement window along the plates, m, in the "
                               "channel frame");
      a.x_to = pa->number_or("x_to", HUGE_VAL,
                             "end of the measurement window along the plates, m, in the "
                             "channel frame");
      if (!(a.x_to > a.x_from)) {
        pa->fail("x_to", fmt::format("the window must be non-empty: x_to = {} m is not greater "
                                     "than x_from = {} m",
                                     a.x_to, a.x_from));
      }
      // The series solution drives the flow along the plates only: a body force with a part
      // across them (a wrong angle, most likely) would be compared against the wrong flow.
      const auto& g = c.fluid.body_force;
      const double g_across = -std::sin(a.angle) * g[0] + std::cos(a.angle) * g[1];
      if (std::abs(g_across) > 1e-9 * std::hypot(g[0], g[1])) {
        pa->fail(pa->has("angle") ? "angle" : "width",
                 fmt::format("fluid.body_force [{}, {}] m/s^2 has a part {:.6g} m/s^2 across "
                             "plates at angle = {} deg; give the channel's direction as angle "
                             "(degrees) or a body force along it",
                             g[0], g[1], g_across, a.angle / deg));
      }
      if (c.poiseuille) pa->fail("width", "give either a poiseuille or a couette analysis");
      c.poiseuille = a;
    }
    for (const auto& o : analysis->tables("oscillation")) {
      OscillationAnalysisSpec a;
      a.name = o.string("name", "prefix of the summary keys, e.g. tip_uy");
      a.signal = o.string("signal", "probes.csv column to analyse, e.g. A.uy");
      a.t_from = o.non_negative_or("t_from", 0.0, "start of the analysis window, s");
      a.t_to = o.non_negative_or("t_to", 0.0, "end of the window, s (0: end of the run)");
      const auto periods = o.integer_or(
          "periods", 1, "whole periods analysed at the window end; 0 = a steady signal");
      if (periods < 0) o.fail("periods", "must be at least 1, or 0 for a steady signal");
      a.periods = static_cast<int>(periods);
      a.smooth = o.non_negative_or("smooth", 0.0, "moving-average window before the analysis, s");
      if (const auto st = o.table("strouhal")) {
        if (a.periods == 0) o.fail("strouhal", "a steady signal (periods = 0) has no frequency");
        for (const auto& q : c.oscillations) {
          if (q.strouhal_length > 0.0) o.fail("strouhal", "only one oscillation block may set it");
        }
        a.strouhal_length = st->positive("length", "reference length L of f L / U, m");
        a.strouhal_velocity = st->positive("velocity", "reference velocity U of f L / U, m/s");
      }
      c.oscillations.push_back(a);
    }
    for (const auto& f : analysis->tables("final")) {
      c.final_values.push_back(
          {f.string("name", "summary key"), f.string("signal", "probes.csv column, e.g. A.ux")});
    }
  }

  doc.reject_unread_keys();  // a typo is the likeliest cause of any later complaint
  if (c.has_fluid) check_cfl_stability(root, c);
  // A user-forced step must be stable for the initial state (largest initial speed, body force).
  if (c.time.dt_fixed && c.has_fluid) {
    double v0 = 0.0;
    for (const auto& r : c.regions)
      v0 = std::max({v0, r.U, std::hypot(r.velocity[0], r.velocity[1])});
    const auto lim =
        kernels::step_limits(c.fluid.h(), c.fluid.c0, v0, c.fluid.nu,
                             std::hypot(c.fluid.body_force[0], c.fluid.body_force[1]),
                             c.time.cfl_acoustic, c.time.cfl_viscous, c.time.cfl_force);
    if (*c.time.dt_fixed > lim.min()) {
      const Table t = root.required_table("time", "");
      t.fail("dt", fmt::format("a fixed step of {:.4g} s is unstable: the limit is {:.4g} s "
                               "(acoustic {:.4g}, viscous {:.4g}, force {:.4g}); lower time.dt or "
                               "remove it to let the solver choose",
                               *c.time.dt_fixed, lim.min(), lim.acoustic, lim.viscous, lim.force));
    }
  }
  c.canonical_text = doc.canonical_text();
  return c;
}

Case load_case_file(const std::string& file, const std::vector<std::string>& overrides) {
  return load_case(CaseDocument(file, overrides));
}

}  // namespace ghostfsi
