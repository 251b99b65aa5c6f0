#include "integrator/probes.hpp"

#include <fmt/format.h>

#include <limits>

#include "analysis/oscillation.hpp"
#include "boundary/moments.hpp"
#include "case/case_error.hpp"
#include "integrator/simulation.hpp"
#include "io/atomic_file.hpp"
#include "sph/density_filter.hpp"

namespace ghostfsi {

ProbeRecorder::ProbeRecorder(const Case& c, const std::filesystem::path& out_dir)
    : case_(c), probes_(c.probes), file_(out_dir / "probes.csv") {
  columns_ = {"t", "step", "kinetic_energy", "momentum_x", "momentum_y"};
  for (const auto& p : probes_) {
    if (p.body.empty()) {
      for (const char* q : {"vx", "vy", "p"}) columns_.push_back(p.name + "." + q);
    } else {
      for (const char* q : {"ux", "uy"}) columns_.push_back(p.name + "." + q);
    }
  }
  for (const auto& f : c.forces) {
    for (const char* q : {"fx", "fy", "fx_pressure", "fy_pressure", "fx_viscous", "fy_viscous"})
      columns_.push_back(f.name + "." + q);
    if (f.coefficient_scale > 0.0)
      for (const char* q : {"cx", "cy"}) columns_.push_back(f.name + "." + q);
  }
  if (c.moments && c.moments->point) {
    for (const char* q : {"M0", "M1_z", "M0p_z", "M1p_zz"})
      columns_.push_back(std::string("moments.") + q);
  }
  // Every analysed signal must exist before the run starts, not at its end.
  for (std::size_t k = 0; k < c.oscillations.size(); ++k) {
    (void)column(c.oscillations[k].signal, fmt::format("analysis.oscillation[{}].signal", k));
  }
  for (std::size_t k = 0; k < c.final_values.size(); ++k) {
    (void)column(c.final_values[k].signal, fmt::format("analysis.final[{}].signal", k));
  }
}

std::size_t ProbeRecorder::column(const std::string& name, const std::string& key) const {
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    if (columns_[k] == name) return k;
  }
  std::string all;
  for (const auto& col : columns_) all += (all.empty() ? "" : ", ") + col;
  throw CaseError(fmt::format("{}: {} = \"{}\" is not a probes.csv column; the columns are: {}",
                              case_.file, key, name, all));
}

void ProbeRecorder::add_analysis(io::Summary& summary) const {
  const std::size_t nc = columns_.size();
  auto series = [&](std::size_t col) {
    std::vector<double> v;
    for (std::size_t r = 0; r + nc <= rows_.size(); r += nc) v.push_back(rows_[r + col]);
    return v;
  };
  const std::vector<double> t = series(0);
  for (std::size_t k = 0; k < case_.oscillations.size(); ++k) {
    const auto& a = case_.oscillations[k];
    auto s = series(column(a.signal, ""));
    if (a.smooth > 0.0) s = analysis::moving_average(t, s, a.smooth);
    const double to = a.t_to > 0.0 ? a.t_to : std::numeric_limits<double>::infinity();
    auto o = a.periods > 0 ? analysis::analyse_oscillation(t, s, a.t_from, to, a.periods)
                           : analysis::analyse_steady(t, s, a.t_from, to);
    if (a.smooth > 0.0 && a.periods > 0 && o.ok) {
      // Where the window keeps less than half of a sine, the periods found are what leaked
      // through it (noise), not the signal it was set for: no result rather than a wrong one.
      // The mean is then the window's time average, with periods 0 as for a steady signal.
      const double gain = analysis::box_filter_gain(o.frequency, a.smooth);
      if (gain < 0.5) {
        o = analysis::analyse_steady(t, s, a.t_from, to);
        o.amplitude = std::numeric_limits<double>::quiet_NaN();
      } else {
        o.amplitude /= gain;
      }
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    summary.set(a.name + "_mean", o.ok ? o.mean : nan);
    summary.set(a.name + "_amplitude", o.ok ? o.amplitude : nan);
    summary.set(a.name + "_frequency_hz", o.ok ? o.frequency : nan);
    summary.set(a.name + "_max", o.ok ? o.mean + o.amplitude : nan);
    summary.set(a.name + "_min", o.ok ? o.mean - o.amplitude : nan);
    summary.set(a.name + "_periods", static_cast<std::int64_t>(o.periods));
    if (a.strouhal_length > 0.0)
      summary.set("strouhal", o.ok ? o.frequency * a.strouhal_length / a.strouhal_velocity : nan);
  }
  for (const auto& f : case_.final_values) {
    const auto s = series(column(f.signal, ""));
    summary.set(f.name, s.empty() ? std::numeric_limits<double>::quiet_NaN() : s.back());
  }
}

double ProbeRecorder::last_time() const {
  return rows_.empty() ? -1.0 : rows_[rows_.size() - columns_.size()];
}

void ProbeRecorder::sample(const Simulation& sim) {
  const auto& s = sim.fluid();
  const auto P = sim.momentum();
  rows_.insert(rows_.end(),
               {sim.time(), static_cast<double>(sim.steps()), sim.kinetic_energy(), P[0], P[1]});
  const auto& c = sim.scene_case();
  for (std::size_t k = 0; k < probes_.size(); ++k) {
    const auto& p = probes_[k];
    if (!p.body.empty()) {
      const auto u = sim.structure()->displacement_at(sim.structure_probe(k));
      rows_.insert(rows_.end(), u.begin(), u.end());
      continue;
    }
    // Each rank's particles' share of the Shepard sums, added over the ranks (on one rank the
    // sum is the identity).
    auto sums = sph::interpolation_sums_at(c.fluid.kernel, sim.grid(), c.fluid.h(), p.x, p.y,
                                           s.x.data(), s.y.data(), s.vx.data(), s.vy.data(),
                                           s.p.data(), s.m.data(), s.rho.data());
    sim.communicator().sum(sums.data(), sums.size());
    const std::array<double, 3> v = sph::shepard_ratio(sums);
    rows_.insert(rows_.end(), v.begin(), v.end());
  }
  sample_forces(sim);
  sample_moments(sim);
}

// The fluid's force on each [[force]] group: the sum of its bodies' segment forces (26)-(27).
void ProbeRecorder::sample_forces(const Simulation& sim) {
  const auto& c = sim.scene_case();
  if (c.forces.empty()) return;
  const auto& segs = sim.structure()->segments();
  const auto& fx = sim.segment_force_x();
  const auto& fy = sim.segment_force_y();
  const auto& vx = sim.segment_viscous_force_x();
  const auto& vy = sim.segment_viscous_force_y();
  for (const auto& f : c.forces) {
    std::vector<bool> in_group(static_cast<std::size_t>(sim.structure()->num_bodies()), false);
    for (const auto& b : f.bodies) in_group[sim.structure()->body_index(b)] = true;
    double sx = 0.0, sy = 0.0, svx = 0.0, svy = 0.0;
    for (std::size_t k = 0; k < segs.size() && k < fx.size(); ++k) {
      if (!in_group[segs[k].body]) continue;
      sx += fx[k];
      sy += fy[k];
      svx += vx[k];
      svy += vy[k];
    }
    rows_.insert(rows_.end(), {sx, sy, sx - svx, sy - svy, svx, svy});
    if (f.coefficient_scale > 0.0)
      rows_.insert(rows_.end(), {sx * f.coefficient_scale, sy * f.coefficient_scale});
  }
}

void ProbeRecorder::sample_moments(const Simulation& sim) {
  const auto& c = sim.scene_case();
  if (!c.moments || !c.moments->point) return;
  const auto& pt = *c.moments->point;
  const parallel::CellGrid* grid = nullptr;
  const sph::FluidState* fluid = nullptr;
  if (!sim.whole_fluid(grid, fluid)) {
    // Only rank 0 writes probes.csv; the other ranks keep the rows' shape.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    rows_.insert(rows_.end(), {nan, nan, nan, nan});
    return;
  }
  const auto m = boundary::kernel_moments_at(c.fluid.kernel, pt[0], pt[1], c.fluid.h(), c.fluid.dx,
                                             c.boundary.ghost_area_ratio, *grid, *fluid,
                                             sim.has_walls() ? &sim.walls() : nullptr);
  rows_.insert(rows_.end(), {m.m0, m.m1_z, m.d0_z, m.d1_zz});
}

void ProbeRecorder::write() const {
  std::string text;
  for (std::size_t k = 0; k < columns_.size(); ++k) text += (k ? "," : "") + columns_[k];
  text += "\n";
  const std::size_t nc = columns_.size();
  for (std::size_t r = 0; r + nc <= rows_.size(); r += nc) {
    for (std::size_t k = 0; k < nc; ++k) {
      text += fmt::format(k == 1 ? "{}{:.0f}" : "{}{:.12g}", k ? "," : "", rows_[r + k]);
    }
    text += "\n";
  }
  io::write_text_atomically(file_, text);
}

}  // namespace ghostfsi
