#include "sph/initial_state.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "boundary/open_boundary.hpp"
#include "case/case_error.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "sph/physics_dispatch.hpp"

namespace ghostfsi::sph {

double TaylorGreenField::decay(double t) const {
  return std::exp(-2.0 * k * k * nu * t);
}
double TaylorGreenField::u(double x, double y, double t) const {
  return U * std::sin(k * x) * std::cos(k * y) * decay(t);
}
double TaylorGreenField::v(double x, double y, double t) const {
  return -U * std::cos(k * x) * std::sin(k * y) * decay(t);
}
double TaylorGreenField::p(double x, double y, double t) const {
  const double d = decay(t);
  return 0.25 * rho0 * U * U * (std::cos(2.0 * k * x) + std::cos(2.0 * k * y)) * d * d;
}

FluidState make_initial_state(const Case& c) {
  const auto& f = c.fluid;
  const auto& d = c.domain;
  const double dx = f.dx;
  const auto nx = static_cast<long>(std::floor((d.x_max - d.x_min) / dx + 1e-9));
  const auto ny = static_cast<long>(std::floor((d.y_max - d.y_min) / dx + 1e-9));
  const double c2 = f.c0 * f.c0;
  // The lattice sums a linear pressure's gradient to M1'_xx of it (1.001 for the cubic spline at
  // h/dx = 1.25, 0.9927 at 1.21). Started at rho0 g (H - y), the interior settles by the rest
  // and by the density's own p / (rho c^2), and the column rings (README, "Walls"). Only a
  // region that starts at the lattice's equilibrium pays for the lattice sum.
  const bool any_equilibrium = std::any_of(c.regions.begin(), c.regions.end(), [](const auto& r) {
    return r.initial == InitialField::hydrostatic && r.lattice_equilibrium;
  });
  const double m1 =
      any_equilibrium
          ? with_kernel(f.kernel, f.h(),
                        [&](const auto& k) { return kernels::lattice_gradient_moment(k, dx); })
          : 1.0;
  std::vector<std::size_t> per_region(c.regions.size(), 0);
  FluidState s;
  auto push = [&](double x, double y, double u, double v, double p) {
    const double rho = kernels::density_from_pressure(p, f.rho0, c2, f.p0);
    s.x.push_back(x);
    s.y.push_back(y);
    s.vx.push_back(u);
    s.vy.push_back(v);
    s.p.push_back(p);
    s.rho.push_back(rho);
    s.m.push_back(rho * dx * dx);
    s.id.push_back(static_cast<std::int64_t>(s.id.size()));
  };
  auto fill = [&](std::size_t r, double x, double y) {
    const auto& reg = c.regions[r];
    ++per_region[r];
    s.zone.push_back(Zone::fluid);
    switch (reg.initial) {
      case InitialField::rest:
        push(x, y, 0.0, 0.0, f.p0);
        break;
      case InitialField::uniform:
        push(x, y, reg.velocity[0], reg.velocity[1], f.p0);
        break;
      case InitialField::taylor_green: {
        const TaylorGreenField tg{reg.U, 2.0 * M_PI / reg.wavelength, f.nu, f.rho0};
        push(x, y, tg.u(x, y, 0.0), tg.v(x, y, 0.0), f.p0 + tg.p(x, y, 0.0));
        break;
      }
      case InitialField::hydrostatic: {
        const double depth = reg.free_surface_y - y;
        const double g = -f.body_force[1];
        if (!reg.lattice_equilibrium) {  // the paper's p = rho0 g (H - y)
          push(x, y, 0.0, 0.0, f.p0 + f.rho0 * g * depth);
          break;
        }
        // dp/dy = -rho g / M1' with p = p0 + c^2 (rho - rho0): rho grows as exp(g depth /
        // (c^2 M1')). The lattice then sums every particle's pressure gradient to its weight.
        const double rho = f.rho0 * std::exp(g * depth / (c2 * m1));
        push(x, y, 0.0, 0.0, kernels::pressure_from_density(rho, f.rho0, c2, f.p0));
        break;
      }
    }
  };
  auto excluded = [&](const FluidRegionSpec& reg, double x, double y) {
    for (const auto& e : reg.exclude) {
      if (e.contains(x, y)) return true;
    }
    return false;
  };
  for (long j = 0; j < ny; ++j) {
    const double y = d.y_min + (static_cast<double>(j) + 0.5) * dx;
    for (long i = 0; i < nx; ++i) {
      const double x = d.x_min + (static_cast<double>(i) + 0.5) * dx;
      // Open-boundary buffers first: they take their lattice points from any region.
      if (const Zone z = boundary::buffer_zone_at(c, x, y); z != Zone::fluid) {
        push(x, y, 0.0, 0.0, z == Zone::outlet ? c.outlet->pressure : f.p0);
        s.zone.push_back(z);
        continue;
      }
      for (std::size_t r = 0; r < c.regions.size(); ++r) {
        const auto& reg = c.regions[r];
        if (!reg.shape.contains(x, y) || excluded(reg, x, y)) continue;
        // The first region holding the point owns it; one with its own lattice fills below.
        if (!reg.own_lattice) fill(r, x, y);
        break;
      }
    }
  }
  // Regions on their own lattice: points (i + 1/2) dx from the unplaced shape's lower-left
  // corner, placed like the shape. A point inside an earlier region is that region's.
  for (std::size_t r = 0; r < c.regions.size(); ++r) {
    const auto& reg = c.regions[r];
    if (!reg.own_lattice) continue;
    const auto box = reg.lattice_base.bounding_box();
    const auto mx = static_cast<long>(std::floor((box.x_max - box.x_min) / dx + 1e-9));
    const auto my = static_cast<long>(std::floor((box.y_max - box.y_min) / dx + 1e-9));
    const double cs = std::cos(reg.lattice_angle), sn = std::sin(reg.lattice_angle);
    for (long j = 0; j < my; ++j) {
      const double v = box.y_min + (static_cast<double>(j) + 0.5) * dx;
      for (long i = 0; i < mx; ++i) {
        const double u = box.x_min + (static_cast<double>(i) + 0.5) * dx;
        if (!reg.lattice_base.contains(u, v)) continue;
        const double du = u - reg.lattice_pivot[0], dv = v - reg.lattice_pivot[1];
        const double x = reg.lattice_pivot[0] + cs * du - sn * dv + reg.lattice_shift[0];
        const double y = reg.lattice_pivot[1] + sn * du + cs * dv + reg.lattice_shift[1];
        if (excluded(reg, x, y)) continue;
        bool earlier = false;
        for (std::size_t q = 0; q < r && !earlier; ++q) {
          earlier = c.regions[q].shape.contains(x, y) && !excluded(c.regions[q], x, y);
        }
        if (!earlier) fill(r, x, y);
      }
    }
  }
  for (std::size_t r = 0; r < c.regions.size(); ++r) {
    if (per_region[r] == 0) {
      throw CaseError(
          fmt::format("{}: [[{}]] holds no particle: it is empty, outside the domain, "
                      "or smaller than dx = {} m; enlarge it or refine fluid.dx",
                      c.file, c.regions[r].label, dx));
    }
  }
  const std::size_t n = s.x.size();
  for (auto* a : {&s.ax, &s.ay, &s.drho, &s.drho_prev, &s.shift_x, &s.shift_y}) a->assign(n, 0.0);
  s.n_owned = n;
  return s;
}

}  // namespace ghostfsi::sph
