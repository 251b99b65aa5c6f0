#include "integrator/simulation.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "analysis/channel_flows.hpp"
#include "boundary/lattice_calibration.hpp"
#include "boundary/line_of_sight.hpp"
#include "boundary/moments.hpp"
#include "boundary/penetration.hpp"
#include "boundary/wall_support.hpp"
#include "case/case_error.hpp"
#include "ghostfsi/kernels/smoothing_kernel.hpp"
#include "ghostfsi/kernels/time_step.hpp"
#include "ghostfsi/kernels/wcsph.hpp"
#include "ghostfsi/parallel/element_partition.hpp"
#include "ghostfsi/parallel/inline.hpp"
#include "ghostfsi/parallel/neighbour_loop.hpp"
#include "integrator/probes.hpp"
#include "io/atomic_file.hpp"
#include "io/fields_writer.hpp"
#include "io/hdf5.hpp"
#include "sph/density_filter.hpp"
#include "sph/fluid_pass.hpp"
#include "sph/initial_state.hpp"
#include "sph/physics_dispatch.hpp"
#include "sph/shift_correction.hpp"

namespace ghostfsi {

namespace fs = std::filesystem;

namespace {
parallel::GridSpec grid_spec_for(const Case& c) {
  parallel::GridSpec g;
  g.x_min = c.domain.x_min;
  g.x_max = c.domain.x_max;
  g.y_min = c.domain.y_min;
  g.y_max = c.domain.y_max;
  g.min_cell = c.fluid.support_radius();
  g.periodic_x = c.domain.periodic_x;
  g.periodic_y = c.domain.periodic_y;
  return g;
}
}  // namespace

Simulation::Simulation(Case c) : Simulation(std::move(c), parallel::Communicator::world()) {}

Simulation::Simulation(Case c, const parallel::Communicator& comm)
    : case_(std::move(c)), comm_(&comm), model_(sph::make_fluid_model(case_.fluid)) {
  if (comm.size() > 1) check_supported_across_ranks();
  if (case_.structure) structure_.emplace(*case_.structure);
  if (structure_ && structure_->has_deformable() && comm.size() > 1) {
    structure_->distribute(
        comm, parallel::partition_elements(structure_->deformable_quads(), structure_->num_nodes(),
                                           comm.size()));
  }
  for (const auto& p : case_.probes) {
    if (p.body.empty()) {
      structure_probes_.push_back(-1);
      continue;
    }
    try {
      (void)structure_->body_index(p.body);
      structure_probes_.push_back(structure_->add_point_probe(p.x, p.y));
    } catch (const std::exception& e) {
      throw CaseError(fmt::format("{}: probe '{}' on body '{}' at ({}, {}): {}", case_.file, p.name,
                                  p.body, p.x, p.y, e.what()));
    }
  }
  if (!case_.has_fluid) return;
  try {
    grid_ = parallel::CellGrid(grid_spec_for(case_));
  } catch (const std::invalid_argument& e) {
    throw CaseError(fmt::format("{}: [domain] is too small for the kernel support {} m: {}",
                                case_.file, case_.fluid.support_radius(), e.what()));
  }
  s_ = sph::make_initial_state(case_);
  if (comm.size() > 1) {
    decomp_ = FluidDecomposition(comm, case_.domain.x_min, case_.domain.x_max,
                                 case_.domain.periodic_x, case_.fluid.support_radius());
    try {
      decomp_.initialise(s_);
    } catch (const std::invalid_argument& e) {
      throw CaseError(fmt::format("{}: {}", case_.file, e.what()));
    }
  }
  open_ = boundary::OpenBoundaries(case_, model_);
  open_.initialise(s_);
  if (decomp_.active()) check_open_boundaries_on_one_rank();
  setup_walls();
}

// What the decomposition does not carry across ranks yet: stop with the key rather than give
// wrong results.
void Simulation::check_supported_across_ranks() const {
  auto refuse = [&](const std::string& key, const std::string& why) {
    throw CaseError(
        fmt::format("{}: {} is not supported on {} MPI ranks yet ({}); run it on one "
                    "rank or without MPI",
                    case_.file, key, comm_->size(), why));
  };
  if (case_.structure && case_.boundary.method == BoundaryMethod::mirror)
    refuse("boundary.method = \"mirror\"", "only the ghost method was checked across ranks");
  if (case_.boundary.consistent_pressure)
    refuse("boundary.ghost_pressure = \"consistent\"", "not checked across ranks");
  if (case_.boundary.calibrated_pressure)
    refuse("boundary.ghost_pressure = \"calibrated\"", "not checked across ranks");
}

// An opening's buffer, its plane and the particles it spawns stay on one rank, so the new
// particles' ids come from one counter, kept the same on every rank by a max after each step.
void Simulation::check_open_boundaries_on_one_rank() {
  const double R = case_.fluid.support_radius();
  auto check = [&](const char* key, double from, double to) {
    if (decomp_.same_slab(from, to)) return;
    throw CaseError(fmt::format(
        "{}: {} from x = {:.6g} to {:.6g} m (buffer, plane and one support beyond it) is cut "
        "between ranks by the slabs {}; run on fewer ranks (open boundaries must lie in one "
        "slab)",
        case_.file, key, from, to, fmt::join(decomp_.cuts(), ", ")));
  };
  if (case_.inlet) {
    const double a = case_.inlet->x - case_.inlet->layers * case_.fluid.dx;
    check("[inlet]", a, case_.inlet->x + R);
    decomp_.keep_in_one_slab(a, case_.inlet->x + R);  // also when the slabs are re-cut
  }
  if (case_.outlet) {
    const double b = case_.outlet->x + case_.outlet->layers * case_.fluid.dx;
    check("[outlet]", case_.outlet->x - R, b);
    decomp_.keep_in_one_slab(case_.outlet->x - R, b);
  }
  open_.counters().next_id =
      static_cast<std::int64_t>(comm_->max(static_cast<double>(open_.counters().next_id)));
}

// Drops the halo copies, [n_owned, size()): the owned particles are in cell order already, so
// the grid keeps their cells and then fits the state again for probes and output.
void Simulation::detach_halo() {
  if (!decomp_.active()) return;
  if (has_walls_ && ghost_ws_.filter_w.size() == s_.size()) {
    // The walls' share of each particle's M0 stays aligned with the owned particles.
    ghost_ws_.filter_w.resize(s_.n_owned);
    ghost_ws_.filter_dw.resize(s_.n_owned);
  }
  decomp_.detach_halo(s_);
  grid_.drop_halo();
}

void Simulation::setup_walls() {
  if (!structure_ || structure_->segments().empty()) return;
  has_walls_ = true;
  mirror_walls_ = case_.boundary.method == BoundaryMethod::mirror;
  slip_of_body_.assign(structure_->num_bodies(), boundary::Slip::no_slip);
  for (const auto& name : case_.boundary.free_slip) {
    slip_of_body_[structure_->body_index(name)] = boundary::Slip::free_slip;
  }
  walls_move_ = structure_->moves();
  walls_.update(*structure_, slip_of_body_, case_.boundary.join_straight_runs);
  walls_.bin(grid_);  // static walls are binned once, here
  check_wall_density();
  ghost_settings_.area_ratio = case_.boundary.ghost_area_ratio;
  ghost_settings_.beta_max = case_.boundary.takeda_beta_max;
  ghost_settings_.consistent_pressure = case_.boundary.consistent_pressure;
  ghost_settings_.calibrated_pressure = case_.boundary.calibrated_pressure;
  if (case_.boundary.calibrated_pressure) {
    try {
      ghost_settings_.calibration = boundary::calibrate_lattice_pressure(
          case_.fluid.kernel, model_.h, case_.fluid.dx,
          kernels::critical_area(case_.fluid.dx * case_.fluid.dx, case_.boundary.ghost_area_ratio));
    } catch (const CaseError& e) {
      throw CaseError(fmt::format("{}: {}", case_.file, e.what()));
    }
  }
  ghost_settings_.wall_acceleration = case_.boundary.wall_acceleration;
  structure_->set_acceleration_average(case_.boundary.wall_acceleration_steps);
  ghost_settings_.dx = case_.fluid.dx;
  const double R = case_.fluid.support_radius();
  const double a_cr =
      kernels::critical_area(case_.fluid.dx * case_.fluid.dx, ghost_settings_.area_ratio);
  // The mirror pass streams its particles and needs no ghost list.
  const int capacity = mirror_walls_ ? 0 : kernels::ghost_count_bound(R, a_cr, kernels::kMaxPieces);
  ghost_ws_.prepare(omp_get_max_threads(), walls_.size(), capacity);
}

// The line-of-sight test holds the segments around a particle in a fixed array; more than that
// means wall elements far finer than the particles.
void Simulation::check_wall_density() const {
  if (walls_.max_segments_around() <= boundary::WallSight::kCapacity) return;
  throw CaseError(fmt::format(
      "{}: up to {} wall segments lie within 3 x 3 cells of the support {:.4g} m, more than the "
      "{} the line-of-sight test holds; use wall elements no shorter than about dx / 2 = {:.4g} m",
      case_.file, walls_.max_segments_around(), case_.fluid.support_radius(),
      boundary::WallSight::kCapacity, 0.5 * case_.fluid.dx));
}

// Half of each segment's force to each of its nodes (27).
void Simulation::apply_segment_forces_to_structure() {
  auto& fx = structure_->fext_x();
  auto& fy = structure_->fext_y();
  std::fill(fx.begin(), fx.end(), 0.0);
  std::fill(fy.begin(), fy.end(), 0.0);
  if (!has_walls_) return;
  const auto& segs = structure_->segments();
  for (std::size_t k = 0; k < segs.size(); ++k) {
    fx[segs[k].a] += 0.5 * ghost_ws_.seg_fx[k];
    fy[segs[k].a] += 0.5 * ghost_ws_.seg_fy[k];
    fx[segs[k].b] += 0.5 * ghost_ws_.seg_fx[k];
    fy[segs[k].b] += 0.5 * ghost_ws_.seg_fy[k];
  }
}

const std::vector<double>& Simulation::slab_cost() {
  cost_.clear();
  if (!has_walls_) return cost_;  // every particle alike: the count
  const double near = case_.parallel.near_wall_weight;
  cost_.resize(s_.n_owned);
  for (std::size_t i = 0; i < s_.n_owned; ++i) {
    const int ix = grid_.cell_x(s_.x[i]);
    const int iy = grid_.cell_y(s_.y[i]);
    const bool inside = ix >= 0 && ix < grid_.nx() && iy >= 0 && iy < grid_.ny();
    cost_[i] = inside && walls_.near_wall(iy * grid_.nx() + ix) ? near : 1.0;
  }
  return cost_;
}

void Simulation::evaluate_rates(double dt) {
  const std::size_t n = s_.size();
  std::optional<ScopedPass> pass(std::in_place, timers_, PassTimers::neighbour_search);
  if (!grid_.bin(s_.x.data(), s_.y.data(), n, decomp_.active() ? s_.n_owned : n)) {
    const std::size_t k = grid_.first_outside();
    throw SimulationError(fmt::format(
        "fluid particle {} left the domain at ({:.6g}, {:.6g}) m at t = {:.6g} s, step {}; "
        "a non-periodic side needs a wall (later issues) or a larger [domain]",
        s_.id[k], s_.x[k], s_.y[k], t_, step_));
  }
  s_.permute(grid_.order(), reorder_scratch_);
  decomp_.after_permute(grid_.order());
  pass.emplace(timers_, PassTimers::fluid_pass);
  vxe_.resize(n);
  vye_.resize(n);
  rhoe_.resize(n);
  inv_rho_.resize(n);
  p_over_rho2_.resize(n);
  vol_.resize(n);
  p_eval_.resize(n);
  const double half = 0.5 * dt;
  // The rates are evaluated at the end of the step, predicted from its start: the velocity with
  // the acceleration of t_n (Euler), the density with its rate at mid-step extrapolated from the
  // last two evaluations (Adams-Bashforth 2); the corrector is the trapezoid of the half kicks.
  // The pressure follows the density, which makes it the position-like variable of the
  // acoustic system, yet it is kicked like a velocity. Predicted by Euler as well, the scheme
  // (Heun's) amplifies an undamped oscillation by 1 + (w dt)^4 / 4 per step: the acoustic modes
  // grow and, at the FSI2 density ratio, so do the bar's surface modes that the fluid's
  // pressure holds. With the extrapolated density rate it damps them by (w dt)^4 / 8 per step
  // for w dt below 0.75 (acoustic modes reach about cfl_acoustic). The velocity keeps Euler's
  // prediction: extrapolated, it would cut the viscous term's stable step from lambda dt = 2
  // to 0.5. The first step has no history and predicts the density by Euler too, and so does a
  // step more than twice the last: after the sliver that lands a run on t_end (a restart with a
  // later t_end), the ratio would multiply a difference of rates that holds no mid-step trend.
  const double ratio = dt > 0.0 && dt_last_ > 0.0 ? dt / dt_last_ : 0.0;
  const double extrapolate = ratio <= 2.0 ? ratio : 0.0;
#pragma omp parallel for schedule(static) if (static_cast <long>(n) > parallel::kMinParallelStream)
  for (std::size_t i = 0; i < n; ++i) {
    vxe_[i] = s_.vx[i] + half * s_.ax[i];
    vye_[i] = s_.vy[i] + half * s_.ay[i];
    const double rho =
        s_.rho[i] + half * (s_.drho[i] + extrapolate * (s_.drho[i] - s_.drho_prev[i]));
    s_.drho_prev[i] = s_.drho[i];
    rhoe_[i] = rho;
    inv_rho_[i] = 1.0 / rho;
    vol_[i] = s_.m[i] * inv_rho_[i];
    const double p =
        kernels::pressure_from_density(rho, model_.rho0, model_.c2, model_.p0);  // (10)
    p_eval_[i] = p;  // the wall passes extrapolate it to their boundary particles
    p_over_rho2_[i] = p * inv_rho_[i] * inv_rho_[i];
  }
  sph::PairInputs in{s_.x.data(),  s_.y.data(),     vxe_.data(), vye_.data(),        s_.m.data(),
                     rhoe_.data(), inv_rho_.data(), vol_.data(), p_over_rho2_.data()};
  if (model_.sum_at_walls && has_walls_) {
    const double R = case_.fluid.support_radius();
    boundary::mark_wall_supported(grid_, walls_, s_.x.data(), s_.y.data(), n, R, wall_reach_);
    own_p_share_.resize(n);
#pragma omp parallel for schedule(static) if (static_cast <long>(n) > parallel::kMinParallelStream)
    for (std::size_t i = 0; i < n; ++i) {
      own_p_share_[i] =
          wall_reach_[i] != 0 ? p_over_rho2_[i] : model_.own_pressure_share(p_over_rho2_[i]);
    }
    in.own_p_share = own_p_share_.data();
  }
  sph::PairOutputs out{s_.ax.data(), s_.ay.data(), s_.drho.data(), s_.shift_x.data(),
                       s_.shift_y.data()};
  if (has_walls_) {
    shift_factor_.assign(n, 0.0);
    out.shift_factor = shift_factor_.data();
  }
  const double shift_scale = model_.beta * v_max_ * (dt > 0.0 ? dt : dt_next_);
  sph::compute_fluid_rates(case_.fluid.kernel, grid_, model_, in, out, shift_scale, fluid_scratch_,
                           has_walls_ ? &walls_ : nullptr);
  if (!has_walls_) {
    correct_shift_velocity(in);
    return;
  }
  pass.emplace(timers_, PassTimers::wall_pass);
  ghost_ws_.filter_w.assign(n, 0.0);
  ghost_ws_.filter_dw.assign(n, 0.0);
  const boundary::GhostPassInputs gin{in, p_eval_.data(), shift_factor_.data()};
  if (mirror_walls_) {
    boundary::mirror_pass(case_.fluid.kernel, grid_, walls_, model_, gin, out, s_.id.data(),
                          ghost_ws_);
  } else {
    boundary::ghost_pass(case_.fluid.kernel, grid_, walls_, model_, ghost_settings_, gin, out,
                         s_.id.data(), ghost_ws_);
  }
  // Each rank's segment forces come from its own particles (halo particles are outside the
  // passes' loops); summed, every rank applies the same forces to its copy of the structure.
  comm_->sum(ghost_ws_.seg_fx.data(), ghost_ws_.seg_fx.size());
  comm_->sum(ghost_ws_.seg_fy.data(), ghost_ws_.seg_fy.size());
  comm_->sum(ghost_ws_.seg_viscous_fx.data(), ghost_ws_.seg_viscous_fx.size());
  comm_->sum(ghost_ws_.seg_viscous_fy.data(), ghost_ws_.seg_viscous_fy.size());
  momentum_residual_max_ = std::max(momentum_residual_max_, momentum_residual());
  correct_shift_velocity(in);
}

void Simulation::correct_shift_velocity(const sph::PairInputs& in) {
  if (!model_.shift_velocity_correction) return;
  const ScopedPass pass(timers_, PassTimers::fluid_pass);
  const std::size_t n = s_.size();
  // Zero first: the pass writes owned particles only, and the last kick runs over the halo too.
  shift_dvx_.assign(n, 0.0);
  shift_dvy_.assign(n, 0.0);
  sph::compute_shift_velocity_correction(case_.fluid.kernel, model_.h, grid_, in, s_.shift_x.data(),
                                         s_.shift_y.data(), {shift_dvx_.data(), shift_dvy_.data()},
                                         has_walls_ ? &walls_ : nullptr);
}

// (27) in sum: what the fluid gains from its pair and wall terms, sum m_i (a_i - g), and what
// the segments get, sum F_s, cancel; relative to sum m_i |a_i - g|. Before the buffers of open
// boundaries replace their particles' rates.
double Simulation::momentum_residual() const {
  // Without the halo, [n_owned, size()), whose rates are not computed here.
  const std::size_t n = s_.n_owned;
  double px = 0.0, py = 0.0, scale = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : px, py, scale) if (static_cast <long>(n) > parallel::kMinParallelStream)
  for (std::size_t i = 0; i < n; ++i) {
    const double ax = s_.ax[i] - model_.gx, ay = s_.ay[i] - model_.gy;
    px += s_.m[i] * ax;
    py += s_.m[i] * ay;
    scale += s_.m[i] * std::sqrt(ax * ax + ay * ay);  // a diagnostic: no need for hypot's care
  }
  if (comm_->size() > 1) {
    double sums[3] = {px, py, scale};
    comm_->sum(sums, 3);
    px = sums[0];
    py = sums[1];
    scale = sums[2];
  }
  for (std::size_t k = 0; k < ghost_ws_.seg_fx.size(); ++k) {
    px += ghost_ws_.seg_fx[k];
    py += ghost_ws_.seg_fy[k];
  }
  return scale > 0.0 ? std::hypot(px, py) / scale : 0.0;
}

void Simulation::count_penetrations() {
  if (!has_walls_) return;
  penetrations_ += comm_->sum(static_cast<double>(
      boundary::count_penetrations(grid_, walls_, s_.x.data(), s_.y.data(), s_.size())));
}

void Simulation::update_pressure_and_limits() {
  const std::size_t n = s_.size();
  double v2max = 0.0, a2max = 0.0;
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(max             \
                                                    : v2max, a2max) \
    reduction(min                                                   \
              : bad) if (static_cast <long>(n) > parallel::kMinParallelStream)
  for (std::size_t i = 0; i < n; ++i) {
    s_.p[i] = kernels::pressure_from_density(s_.rho[i], model_.rho0, model_.c2, model_.p0);
    const double v2 = s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i];
    const double a2 = s_.ax[i] * s_.ax[i] + s_.ay[i] * s_.ay[i];
    if (!std::isfinite(v2 + a2 + s_.rho[i] + s_.x[i] + s_.y[i])) bad = std::min(bad, i);
    v2max = std::max(v2max, v2);
    a2max = std::max(a2max, a2);
  }
  if (comm_->size() > 1) {
    // The step limit is global; a non-finite state anywhere stops every rank.
    double m[3] = {v2max, a2max, bad < n ? 1.0 : 0.0};
    comm_->max(m, 3);
    v2max = m[0];
    a2max = m[1];
    if (m[2] > 0.0 && bad == n) {
      throw SimulationError(
          fmt::format("NaN or infinity in the fluid state on another rank at t = {:.6g} s, step {}",
                      t_, step_));
    }
  }
  if (bad < n) {
    throw SimulationError(fmt::format(
        "NaN or infinity in the state of fluid particle {} at t = {:.6g} s, step {} (dt = {:.4g} "
        "s); the step was unstable: lower time.cfl_acoustic or time.dt, or check the forces",
        s_.id[bad], t_, step_, dt_last_));
  }
  v_max_ = std::sqrt(v2max);
  a_max_ = std::sqrt(a2max);
}

double Simulation::stable_dt() const {
  const auto& ts = case_.time;
  if (ts.dt_fixed) return *ts.dt_fixed;
  if (!case_.has_fluid) {
    // A structure alone sub-cycles inside each step at its own critical step; the outer step
    // is the sampling interval of the probes, so the signals are as fine as asked for.
    const auto& o = case_.output;
    const double sample = o.probes_every > 0.0   ? o.probes_every
                          : o.fields_every > 0.0 ? o.fields_every
                                                 : ts.t_end / 1000.0;
    return std::min(sample, ts.dt_max);
  }
  const auto lim = kernels::step_limits(model_.h, model_.c, v_max_, model_.nu, a_max_,
                                        ts.cfl_acoustic, ts.cfl_viscous, ts.cfl_force);
  return std::min(lim.min(), ts.dt_max);
}

void Simulation::initialise() {
  t_ = 0.0;
  step_ = 0;
  if (!case_.has_fluid) {
    dt_next_ = stable_dt();
    return;
  }
  update_pressure_and_limits();
  dt_next_ = stable_dt();
  decomp_.attach_halo(s_);
  evaluate_rates(0.0);
  detach_halo();
  if (open_.active()) open_.impose_rates(s_);
  update_pressure_and_limits();
  dt_next_ = stable_dt();
  kinetic_energy_0_ = kinetic_energy();
}

bool Simulation::finished() const {
  return t_ >= case_.time.t_end;
}

void Simulation::step() {
  double dt = dt_next_;
  const double remaining = case_.time.t_end - t_;
  // Land on t_end exactly, also when the step falls short of it by a round-off sliver.
  if (dt >= remaining - 1e-9 * dt) dt = remaining;
  // One velocity-Verlet step of fluid and structure together, both at t_n at the start:
  //   structure: half kick with the segment forces of t_n (27), drift to t_{n+1};
  //   fluid: half kick, drift, evaluation against the walls at t_{n+1}, half kick;
  //   structure: half kick with the segment forces of t_{n+1}.
  // Each force enters both half kicks at the time it belongs to. Holding the forces of t_n
  // over the whole structure step instead (a staggered scheme) lags the fluid's reaction by
  // one step, which is negative damping: at the FSI2 density ratio the bar's thickness modes
  // grew e-fold every 0.01 s (about 80 steps at dx = 0.01; the estimate k dt / 2m with the
  // fluid's stiffness k = rho c^2 l / h on a surface node of mass m gives 0.008 s).
  // The walls' velocity in the evaluation is the structure's at t_{n+1}, predicted with the
  // forces of t_n, as the fluid's own velocity is.
  if (structure_) {
    {
      const ScopedPass pass(timers_, PassTimers::structure);
      apply_segment_forces_to_structure();
      if (case_.has_fluid) {
        structure_->begin_step(dt, t_);
      } else {
        structure_->advance(dt, t_);
      }
    }
    if (has_walls_ && walls_move_) {
      const ScopedPass pass(timers_, PassTimers::neighbour_search);
      walls_.update(*structure_, slip_of_body_, case_.boundary.join_straight_runs);
      walls_.bin(grid_);
      check_wall_density();
    }
  }
  if (case_.has_fluid) advance_fluid(dt);
  if (structure_ && case_.has_fluid) {
    const ScopedPass pass(timers_, PassTimers::structure);
    apply_segment_forces_to_structure();
    structure_->end_step();
  }
  ++step_;
  t_ = dt == remaining ? case_.time.t_end : t_ + dt;
  dt_last_ = dt;
  if (case_.has_fluid) {
    const int every = case_.fluid.density_filter_every;
    if (every > 0 && step_ % every == 0) {
      const ScopedPass pass(timers_, PassTimers::density_filter);
      // (14), omega = 1 as in the paper; the boundary particles' sums are those of this step's
      // wall pass, at the same positions (a ghost's density offset depends on geometry only; a
      // mirror particle's carries its source's predicted density of the evaluation, off by
      // O(dt^2)). The halo copies first get their owners' densities of the end of the step.
      decomp_.refresh_halo(s_.rho);
      sph::correct_density(case_.fluid.kernel, grid_, model_, 1.0, s_.x.data(), s_.y.data(),
                           s_.m.data(), s_.rho.data(),
                           has_walls_ ? ghost_ws_.filter_w.data() : nullptr,
                           has_walls_ ? ghost_ws_.filter_dw.data() : nullptr, rhoe_.data(),
                           has_walls_ ? &walls_ : nullptr);
      s_.rho.swap(rhoe_);
    }
    {
      const ScopedPass exchange(timers_, PassTimers::exchange);
      detach_halo();
    }
    if (open_.active()) {
      const ScopedPass pass(timers_, PassTimers::open_boundaries);
      open_.update(s_, t_, dt);
      if (comm_->size() > 1) {
        auto& id = open_.counters().next_id;  // exact as a double below 2^53
        id = static_cast<std::int64_t>(comm_->max(static_cast<double>(id)));
      }
    }
    const ScopedPass pass(timers_, PassTimers::integration);
    update_pressure_and_limits();
  }
  dt_next_ = stable_dt();
}

void Simulation::advance_fluid(double dt) {
  const std::size_t n = s_.size();
  const double half = 0.5 * dt;
  const auto& d = case_.domain;
  const double lx = d.x_max - d.x_min;
  const double ly = d.y_max - d.y_min;
  std::optional<ScopedPass> pass(std::in_place, timers_, PassTimers::integration);
#pragma omp parallel for schedule(static) if (static_cast <long>(n) > parallel::kMinParallelStream)
  for (std::size_t i = 0; i < n; ++i) {
    s_.vx[i] += half * s_.ax[i];
    s_.vy[i] += half * s_.ay[i];
    s_.rho[i] += half * s_.drho[i];
    double x = s_.x[i] + dt * s_.vx[i] + s_.shift_x[i];
    double y = s_.y[i] + dt * s_.vy[i] + s_.shift_y[i];
    if (d.periodic_x) x = x < d.x_min ? x + lx : (x >= d.x_max ? x - lx : x);
    if (d.periodic_y) y = y < d.y_min ? y + ly : (y >= d.y_max ? y - ly : y);
    s_.x[i] = x;
    s_.y[i] = y;
  }
  // On several ranks: new slabs if the ranks' costs drifted apart
  // (parallel.rebalance_imbalance), particles that left their slab move, then the halo is added.
  pass.emplace(timers_, PassTimers::exchange);
  if (decomp_.active())
    (void)decomp_.rebalance(s_, case_.parallel.rebalance_imbalance, slab_cost());
  decomp_.migrate(s_);
  decomp_.attach_halo(s_);
  pass.reset();
  evaluate_rates(dt);
  if (open_.active()) {
    const ScopedPass ob(timers_, PassTimers::open_boundaries);
    open_.impose_rates(s_);
  }
  pass.emplace(timers_, PassTimers::integration);
  const std::size_t n1 = s_.size();  // n, unless particles migrated or a halo came
#pragma omp parallel for schedule(static) if (static_cast <long>(n1) > parallel::kMinParallelStream)
  for (std::size_t i = 0; i < n1; ++i) {
    s_.vx[i] += half * s_.ax[i];
    s_.vy[i] += half * s_.ay[i];
    s_.rho[i] += half * s_.drho[i];
  }
  if (model_.shift_velocity_correction) {
    // The displacement of this evaluation moves the particles in the next drift; their
    // velocity follows now. Buffer particles are not displaced (impose_rates).
#pragma omp parallel for schedule(static) if (static_cast <long>(n1) > parallel::kMinParallelStream)
    for (std::size_t i = 0; i < n1; ++i) {
      if (s_.zone[i] != sph::Zone::fluid) continue;
      s_.vx[i] += shift_dvx_[i];
      s_.vy[i] += shift_dvy_[i];
    }
  }
}

std::array<double, 2> Simulation::momentum() const {
  double p[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < s_.n_owned; ++i) {
    p[0] += s_.m[i] * s_.vx[i];
    p[1] += s_.m[i] * s_.vy[i];
  }
  comm_->sum(p, 2);
  return {p[0], p[1]};
}

double Simulation::momentum_scale() const {
  double sum = 0.0;
  for (std::size_t i = 0; i < s_.n_owned; ++i) sum += s_.m[i] * std::hypot(s_.vx[i], s_.vy[i]);
  return comm_->sum(sum);
}

double Simulation::fluid_mass() const {
  double m = 0.0;
  for (std::size_t i = 0; i < s_.n_owned; ++i) m += s_.m[i];
  return comm_->sum(m);
}

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < s_.n_owned; ++i) {
    e += 0.5 * s_.m[i] * (s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i]);
  }
  return comm_->sum(e);
}

// ---------------------------------------------------------------------------------------------
// Everything a restart needs, by name: one list serves the writer and the reader.
template <class Self, class Arrays, class Scalars>
void Simulation::visit_checkpoint(Self& self, Arrays&& arrays, Scalars&& scalars) {
  auto& s = self.s_;
  for (auto [name, v] : {std::pair{"x", &s.x},
                         {"y", &s.y},
                         {"vx", &s.vx},
                         {"vy", &s.vy},
                         {"rho", &s.rho},
                         {"p", &s.p},
                         {"m", &s.m},
                         {"ax", &s.ax},
                         {"ay", &s.ay},
                         {"drho", &s.drho},
                         {"drho_prev", &s.drho_prev},
                         {"shift_x", &s.shift_x},
                         {"shift_y", &s.shift_y},
                         {"frame_times", &self.frame_times_},
                         {"probe_rows", &self.probe_rows_},
                         // The walls' forces of the last evaluation drive the next structure step.
                         {"segment_force_x", &self.ghost_ws_.seg_fx},
                         {"segment_force_y", &self.ghost_ws_.seg_fy}}) {
    arrays(name, *v);
  }
  for (auto [name, v] : {std::pair{"id", &s.id},
                         {"frame_steps", &self.frame_steps_},
                         {"frame_counts", &self.frame_counts_}}) {
    arrays(name, *v);
  }
  for (auto [name, v] : {std::pair{"t", &self.t_},
                         {"dt_next", &self.dt_next_},
                         {"dt_last", &self.dt_last_},
                         {"v_max", &self.v_max_},
                         {"a_max", &self.a_max_},
                         {"kinetic_energy_0", &self.kinetic_energy_0_},
                         {"poiseuille_transient_error", &self.poiseuille_transient_error_},
                         {"poiseuille_transient_t", &self.poiseuille_transient_t_},
                         {"momentum_residual_max", &self.momentum_residual_max_},
                         {"penetrations", &self.penetrations_},
                         {"next_fields_t", &self.next_fields_t_},
                         {"next_probes_t", &self.next_probes_t_},
                         {"next_checkpoint_t", &self.next_checkpoint_t_}}) {
    scalars(name, *v);
  }
}

void Simulation::save_checkpoint(const fs::path& file) {
  if (structure_) structure_->gather_element_state();  // the enhanced parameters of all elements
  if (decomp_.active()) {
    // One file, as on one rank: every rank's particles (rank by rank, each in its order, which a
    // restart on as many ranks restores) and the counters' sums, written by rank 0.
    decomp_.gather(s_, gathered_);
    auto& oc = open_.counters();
    const auto mine = oc;
    double c[5] = {oc.mass_in, oc.mass_out, oc.mass_lost, oc.flux_in_integral,
                   oc.flux_out_integral};
    comm_->sum(c, 5);
    if (!comm_->is_root()) return;
    oc.mass_in = c[0];
    oc.mass_out = c[1];
    oc.mass_lost = c[2];
    oc.flux_in_integral = c[3];
    oc.flux_out_integral = c[4];
    std::swap(s_, gathered_);
    struct Restore {
      Simulation& sim;
      const boundary::OpenBoundaryCounters& oc;
      ~Restore() {
        std::swap(sim.s_, sim.gathered_);
        sim.open_.counters() = oc;
      }
    } restore{*this, mine};
    write_checkpoint_file(file);
    return;
  }
  write_checkpoint_file(file);
}

void Simulation::write_checkpoint_file(const fs::path& file) const {
  io::commit_atomically(file, [&](const fs::path& tmp) {
    io::H5File f(tmp.string(), io::H5File::Mode::create);
    visit_checkpoint(
        *this, [&](const char* name, const auto& v) { f.write(name, v); },
        [&](const char* name, double v) { f.write_attribute(name, v); });
    if (structure_) f.write("structure_state", structure_->state());
    if (open_.active()) {
      f.write("zone", s_.zone_codes(s_.size()));
      const auto& oc = open_.counters();
      f.write("open_boundary_mass",
              std::vector<double>{oc.mass_in, oc.mass_out, oc.mass_lost, oc.flux_in_integral,
                                  oc.flux_out_integral, oc.flux_time});
      f.write_attribute("open_boundary_next_id", oc.next_id);
    }
    f.write_attribute("step", step_);
    if (decomp_.active()) {
      f.write("mpi_cuts", decomp_.cuts());
      f.write_attribute("ranks", static_cast<std::int64_t>(comm_->size()));
    }
    f.write_attribute("case_name", case_.name);
    f.write_attribute("case_text", case_.canonical_text);
    f.write_attribute("version", std::string(GHOSTFSI_VERSION));
  });
}

void Simulation::load_checkpoint(const fs::path& file) {
  if (!fs::exists(file)) {
    throw CaseError(
        fmt::format("--restart: no checkpoint at {}; restart from the output folder of "
                    "a run that had output.checkpoint_every > 0",
                    file.string()));
  }
  io::H5File f(file.string(), io::H5File::Mode::read);
  const std::string name = f.read_attribute_string("case_name");
  if (name != case_.name) {
    throw CaseError(fmt::format("--restart: {} belongs to case '{}', not '{}' ({})", file.string(),
                                name, case_.name, case_.file));
  }
  visit_checkpoint(
      *this,
      [&](const char* key, auto& v) {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::vector<double>>) {
          // A checkpoint written before the density predictor kept its history has none: the
          // first step then predicts as the very first step of a run does.
          if (&v == &s_.drho_prev && !f.has(key)) return;
          v = f.read_doubles(key);
        } else {
          v = f.read_int64(key);
        }
      },
      [&](const char* key, double& v) { v = f.read_attribute_double(key); });
  s_.n_owned = s_.x.size();
  if (s_.drho_prev.size() != s_.size()) s_.drho_prev = s_.drho;
  s_.zone.assign(s_.size(), sph::Zone::fluid);
  if (open_.active()) {
    const auto zone = f.read_int64("zone");
    const auto mass = f.read_doubles("open_boundary_mass");
    if (zone.size() != s_.size() || mass.size() != 6) {
      throw CaseError(fmt::format("--restart: {} holds no open-boundary state that fits {}",
                                  file.string(), case_.file));
    }
    for (std::size_t i = 0; i < zone.size(); ++i) s_.zone[i] = static_cast<sph::Zone>(zone[i]);
    auto& oc = open_.counters();
    oc.mass_in = mass[0];
    oc.mass_out = mass[1];
    oc.mass_lost = mass[2];
    oc.flux_in_integral = mass[3];
    oc.flux_out_integral = mass[4];
    oc.flux_time = mass[5];
    oc.next_id = f.read_attribute_int("open_boundary_next_id");
  }
  step_ = f.read_attribute_int("step");
  if (decomp_.active()) {
    if (!f.has("mpi_cuts")) {
      throw CaseError(
          fmt::format("--restart: {} was written by a run on one rank; restart it on "
                      "one rank (checkpoints restart on the rank count that wrote them)",
                      file.string()));
    }
    try {
      decomp_.restore(s_, f.read_doubles("mpi_cuts"));
    } catch (const std::invalid_argument& e) {
      throw CaseError(
          fmt::format("--restart: {}: {}; restart on that many ranks", file.string(), e.what()));
    }
    // Every rank read the file itself: the same one (not one another run replaced meanwhile)?
    const double st = static_cast<double>(step_);
    if (comm_->max(st) != comm_->min(st)) {
      throw CaseError(
          fmt::format("--restart: the ranks read different checkpoints from {}; is "
                      "another run writing into that folder?",
                      file.string()));
    }
    if (!comm_->is_root()) {
      // The file holds the sums of what crossed the openings; rank 0 carries them on.
      auto& oc = open_.counters();
      oc.mass_in = oc.mass_out = oc.mass_lost = oc.flux_in_integral = oc.flux_out_integral = 0.0;
    }
  } else if (f.has("mpi_cuts")) {
    throw CaseError(fmt::format("--restart: {} was written on {} MPI ranks; restart it on as many",
                                file.string(), f.read_attribute_int("ranks")));
  }
  if (structure_) {
    try {
      structure_->set_state(f.read_doubles("structure_state"));
    } catch (const std::exception& e) {
      throw CaseError(
          fmt::format("--restart: {} does not fit {}: {}", file.string(), case_.file, e.what()));
    }
  }
}

// ---------------------------------------------------------------------------------------------
double Simulation::zeroth_moment(std::uint32_t i) const {
  // (17): fluid neighbours and the particle itself, plus its ghosts or mirror particles
  // (summed by the wall pass at these positions).
  double m0 = sph::with_kernel(case_.fluid.kernel, model_.h, [&](const auto& k) {
    parallel::CellRange ranges[parallel::kMaxRanges];
    const int nr = parallel::ranges_of_point(grid_, s_.x[i], s_.y[i], ranges);
    double sum = k.w(0.0) * s_.m[i] / s_.rho[i];
    parallel::for_each_neighbour(ranges, nr, s_.x.data(), s_.y.data(), s_.x[i], s_.y[i],
                                 k.support_radius() * k.support_radius(),
                                 [&](std::uint32_t j, double, double, double r2) {
                                   sum += k.w(std::sqrt(r2)) * s_.m[j] / s_.rho[j];
                                 });
    return sum;
  });
  if (has_walls_ && !ghost_ws_.filter_w.empty()) m0 += ghost_ws_.filter_w[i];
  return m0;
}

// M0 (17) of the still-water analysis on several ranks: the particles it is asked for go to
// every rank, each adds its own particles' share of the fluid sum, and the owner adds the
// particle's own term and its ghosts' (kept per particle from the last wall pass).
double Simulation::m0_max_error_across_ranks() const {
  const auto& a = *case_.still_water;
  const double H = a.free_surface_y;
  const double support = case_.fluid.support_radius();
  std::vector<double> mine;  // x, y, own term + ghosts
  for (std::uint32_t i = 0; i < s_.n_owned; ++i) {
    if (std::abs(s_.x[i] - a.x_line) > case_.fluid.dx || s_.y[i] > H - support) continue;
    const double self = sph::with_kernel(case_.fluid.kernel, model_.h, [&](const auto& k) {
      return k.w(0.0) * s_.m[i] / s_.rho[i];
    });
    const double ghosts = has_walls_ && !ghost_ws_.filter_w.empty() ? ghost_ws_.filter_w[i] : 0.0;
    mine.insert(mine.end(), {s_.x[i], s_.y[i], self + ghosts});
  }
  std::vector<double> all;
  std::vector<int> counts;
  comm_->gather(mine, all, counts);
  double n = static_cast<double>(all.size());
  comm_->broadcast(&n, 1);
  all.resize(static_cast<std::size_t>(n));
  comm_->broadcast(all.data(), all.size());
  const std::size_t m = all.size() / 3;
  std::vector<double> sum(m, 0.0);
  sph::with_kernel(case_.fluid.kernel, model_.h, [&](const auto& k) {
    const double rc2 = k.support_radius() * k.support_radius();
    for (std::size_t t = 0; t < m; ++t) {
      parallel::CellRange ranges[parallel::kMaxRanges];
      const int nr = parallel::ranges_of_point(grid_, all[3 * t], all[3 * t + 1], ranges);
      // r2 > 0 leaves out the particle itself, whose term the owner added.
      parallel::for_each_neighbour(ranges, nr, s_.x.data(), s_.y.data(), all[3 * t], all[3 * t + 1],
                                   rc2, [&](std::uint32_t j, double, double, double r2) {
                                     sum[t] += k.w(std::sqrt(r2)) * s_.m[j] / s_.rho[j];
                                   });
    }
    return 0;
  });
  comm_->sum(sum.data(), m);
  double err = 0.0;
  for (std::size_t t = 0; t < m; ++t) err = std::max(err, std::abs(sum[t] + all[3 * t + 2] - 1.0));
  return err;
}

bool Simulation::whole_fluid(const parallel::CellGrid*& grid, const sph::FluidState*& state) const {
  grid = &grid_;
  state = &s_;
  if (!decomp_.active()) return true;
  decomp_.gather(s_, whole_);
  if (!comm_->is_root()) return false;
  // The same cells as grid_, so the walls binned into grid_ are found there too.
  if (whole_grid_.nx() == 0) whole_grid_ = parallel::CellGrid(grid_spec_for(case_));
  (void)whole_grid_.bin(whole_.x.data(), whole_.y.data(), whole_.size());
  whole_.permute(whole_grid_.order(), whole_scratch_);
  grid = &whole_grid_;
  state = &whole_;
  return true;
}

void Simulation::write_moments_line(const fs::path& file) const {
  if (!case_.moments || case_.moments->points == 0) return;
  const parallel::CellGrid* grid = nullptr;
  const sph::FluidState* fluid = nullptr;
  if (!whole_fluid(grid, fluid)) return;
  const auto& a = *case_.moments;
  std::string text = "x,y,M0,M1_z,M0p_z,M1p_zz,M0_ghosts\n";
  for (int k = 0; k < a.points; ++k) {
    const double y = a.y_from + (a.y_to - a.y_from) * k / (a.points - 1);
    const auto m = boundary::kernel_moments_at(case_.fluid.kernel, a.line_x, y, model_.h,
                                               case_.fluid.dx, case_.boundary.ghost_area_ratio,
                                               *grid, *fluid, has_walls_ ? &walls_ : nullptr);
    text += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", a.line_x, y, m.m0,
                        m.m1_z, m.d0_z, m.d1_zz, m.ghost_m0);
  }
  io::write_text_atomically(file, text);
}

double Simulation::poiseuille_error() const {
  const auto& a = *case_.poiseuille;
  // The channel frame: x' along the plates, y' across (the identity with the defaults); the
  // body force lies along x' (checked when the case is read).
  const double cs = std::cos(a.angle), sn = std::sin(a.angle);
  const double F = cs * model_.gx + sn * model_.gy;
  double e2 = 0.0, r2 = 0.0;
  std::size_t counted = 0;
  for (std::size_t i = 0; i < s_.n_owned; ++i) {
    const double rx = s_.x[i] - a.origin[0], ry = s_.y[i] - a.origin[1];
    const double xp = cs * rx + sn * ry;
    if (xp < a.x_from || xp > a.x_to) continue;
    ++counted;
    const double y = -sn * rx + cs * ry - a.y0;
    const double along = cs * s_.vx[i] + sn * s_.vy[i];
    const double across = -sn * s_.vx[i] + cs * s_.vy[i];
    const double u = a.wall_velocity > 0.0
                         ? analysis::couette_velocity(y, t_, a.width, model_.nu, a.wall_velocity)
                         : analysis::poiseuille_velocity(y, t_, a.width, model_.nu, F);
    e2 += (along - u) * (along - u) + across * across;
    r2 += u * u;
  }
  if (comm_->size() > 1) {
    double sums[3] = {e2, r2, static_cast<double>(counted)};
    comm_->sum(sums, 3);
    e2 = sums[0];
    r2 = sums[1];
    counted = static_cast<std::size_t>(sums[2]);
  }
  if (counted == 0) {
    throw SimulationError(fmt::format(
        "{}: [analysis.poiseuille] finds no fluid particle in its window x_from..x_to = "
        "{:.6g}..{:.6g} m (channel frame, angle {:.6g} deg, origin "
        "[{:.6g}, {:.6g}] m) at t = {:.6g} s; move the window or origin onto the channel",
        case_.file, a.x_from, a.x_to, a.angle * 180.0 / M_PI, a.origin[0], a.origin[1], t_));
  }
  return std::sqrt(e2 / r2);
}

void Simulation::add_analysis(io::Summary& s) const {
  if (has_walls_) {
    s.set("momentum_residual_max", momentum_residual_max_);
    // Fluid particles found behind a wetted surface, summed over the probe samples.
    s.set("penetrations", static_cast<std::int64_t>(penetrations_));
    // The calibration at dx/2 and 3 dx/2 from a wall (the residual times dx: dimensionless).
    if (ghost_settings_.calibrated_pressure) {
      const auto& cal = ghost_settings_.calibration;
      for (int k = 0; k < std::min(cal.rows, 2); ++k) {
        const auto& w = cal.row[static_cast<std::size_t>(k)];
        s.set(fmt::format("ghost_pressure_residual_row{}", k + 1), w.residual * cal.dx);
        s.set(fmt::format("ghost_pressure_weight_normal_row{}", k + 1), w.normal);
        s.set(fmt::format("ghost_pressure_weight_tangential_row{}", k + 1), w.tangential);
      }
    }
  }
  if (open_.active()) {
    // Mass flux through each plane per unit depth, averaged from analysis.flux_t_from; the
    // crossings count the same mass in whole particles (bookkeeping, exact over long times).
    const auto& oc = open_.counters();
    const double span = oc.flux_time;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::int64_t buffer = 0;
    for (const auto z : s_.zone) buffer += z != sph::Zone::fluid;
    // Each rank counted what crossed on its slab (the sum is the identity on one rank); the
    // time span is the same everywhere.
    double c[6] = {oc.flux_in_integral, oc.flux_out_integral, oc.mass_in,
                   oc.mass_out,         oc.mass_lost,         static_cast<double>(buffer)};
    comm_->sum(c, 6);
    s.set("inflow_rate", span > 0.0 ? c[0] / span : nan);            // kg/(s m)
    s.set("outflow_rate", span > 0.0 ? c[1] / span : nan);           // kg/(s m)
    s.set("inflow_crossings_rate", span > 0.0 ? c[2] / span : nan);  // kg/(s m)
    s.set("outflow_crossings_rate", span > 0.0 ? c[3] / span : nan);
    s.set("backflow_mass", c[4]);  // kg/m, whole run
    s.set("buffer_particles", static_cast<std::int64_t>(c[5]));
  }
  if (case_.poiseuille) {
    s.set("velocity_l2_error_transient", poiseuille_transient_error_);
    s.set("t_transient", poiseuille_transient_t_);
    s.set("velocity_l2_error", poiseuille_error());
  }
  if (case_.still_water) {
    const auto& a = *case_.still_water;
    const double g = std::hypot(model_.gx, model_.gy);
    const double H = a.free_surface_y;
    const double support = case_.fluid.support_radius();
    double e2 = 0.0, r2 = 0.0, m0_err = 0.0, v2 = 0.0;
    for (std::uint32_t i = 0; i < s_.n_owned; ++i) {
      v2 += s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i];
      if (std::abs(s_.x[i] - a.x_line) > case_.fluid.dx) continue;
      const double p_ref = model_.rho0 * g * (H - s_.y[i]);
      e2 += (s_.p[i] - model_.p0 - p_ref) * (s_.p[i] - model_.p0 - p_ref);
      r2 += p_ref * p_ref;
      // M0 from the bottom (first layer included) up to the support radius (2h for the
      // cubic spline) below the free surface, where the surface and not a wall truncates it. (On
      // several ranks a particle's neighbours may lie on another rank: m0_max_error_across_ranks.)
      if (comm_->size() == 1 && s_.y[i] <= H - support)
        m0_err = std::max(m0_err, std::abs(zeroth_moment(i) - 1.0));
    }
    double n = static_cast<double>(s_.n_owned);
    if (comm_->size() > 1) {
      double sums[4] = {e2, r2, v2, n};
      comm_->sum(sums, 4);
      e2 = sums[0];
      r2 = sums[1];
      v2 = sums[2];
      n = sums[3];
      m0_err = m0_max_error_across_ranks();
    }
    s.set("pressure_l2_error", std::sqrt(e2 / r2));
    s.set("m0_max_error", m0_err);
    s.set("velocity_l2", std::sqrt(v2 / n));  // (31)
  }
  if (case_.taylor_green) {
    const auto& a = *case_.taylor_green;
    const sph::TaylorGreenField tg{a.U, 2.0 * M_PI / a.wavelength, case_.fluid.nu,
                                   case_.fluid.rho0};
    double err2 = 0.0, ref2 = 0.0;
    for (std::size_t i = 0; i < s_.n_owned; ++i) {
      const double u = tg.u(s_.x[i], s_.y[i], t_);
      const double v = tg.v(s_.x[i], s_.y[i], t_);
      err2 += (s_.vx[i] - u) * (s_.vx[i] - u) + (s_.vy[i] - v) * (s_.vy[i] - v);
      ref2 += u * u + v * v;
    }
    if (comm_->size() > 1) {
      double sums[2] = {err2, ref2};
      comm_->sum(sums, 2);
      err2 = sums[0];
      ref2 = sums[1];
    }
    // Exact energy: the particles' own initial energy times the analytic decay exp(-4 k^2 nu t).
    const double ke_exact = kinetic_energy_0_ * tg.decay(t_) * tg.decay(t_);
    const double ke = kinetic_energy();
    s.set("velocity_l2_error", std::sqrt(err2 / ref2));
    s.set("kinetic_energy_error", std::abs(ke - ke_exact) / ke_exact);
    s.set("kinetic_energy", ke);
    s.set("kinetic_energy_exact", ke_exact);
    // The viscosity whose analytic decay would remove the energy the particles lost: the scheme's
    // own dissipation (the pressure term's noise, the displacement, the filter) reads as its
    // excess over 1, comparable across Reynolds numbers where the energy error is not.
    if (tg.nu > 0.0 && t_ > 0.0 && ke > 0.0) {
      s.set("effective_viscosity_ratio",
            std::log(kinetic_energy_0_ / ke) / (4.0 * tg.k * tg.k * tg.nu * t_));
    }
  }
}

io::Summary Simulation::run(const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const fs::path out = opt.out_dir;
  fs::create_directories(out);
  io::Summary summary;
  std::int64_t step_begin = 0;  // the first step of this process (a restart continues)
  summary.set("case", case_.name);
  summary.set("status", std::string("running"));
  auto fill_common = [&] {
    summary.set("steps", step_);
    summary.set("t", t_);
    summary.set("t_end", case_.time.t_end);
    summary.set("wall_seconds",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    const double n_fluid = comm_->sum(static_cast<double>(s_.n_owned));
    summary.set("n_fluid", static_cast<std::int64_t>(n_fluid));
    // With kinetic_energy in probes.csv it gives the RMS speed, sqrt(2 KE / M), of any case.
    if (case_.has_fluid) summary.set("fluid_mass", fluid_mass());
    summary.set("n_nodes", static_cast<std::int64_t>(structure_ ? structure_->num_nodes() : 0));
    summary.set("n_segments",
                static_cast<std::int64_t>(structure_ ? structure_->segments().size() : 0));
    summary.set("threads", static_cast<std::int64_t>(omp_get_max_threads()));
    summary.set("ranks", static_cast<std::int64_t>(comm_->size()));
    summary.set("rebalances", static_cast<std::int64_t>(decomp_.rebalances()));
    if (case_.has_fluid) {
      summary.set("h", model_.h);
      summary.set("c0", model_.c);
    }
    summary.set("dt_last", dt_last_);
    // Each pass's time on the slowest rank, which sets the pace.
    double total = 0.0, output = 0.0;
    for (int k = 0; k < PassTimers::kCount; ++k) {
      const double sec = comm_->max(timers_.seconds[k]);
      summary.set(std::string("seconds_") + PassTimers::names[k], sec);
      total += sec;
      if (k == PassTimers::output) output = sec;
    }
    // Fluid particles times steps over the time of the passes (the loop without output).
    if (case_.has_fluid && total > output) {
      summary.set("particle_steps_per_second",
                  n_fluid * static_cast<double>(step_ - step_begin) / (total - output));
    }
  };

  // On several ranks every rank runs this loop (the samples and reductions are collective) and
  // rank 0 alone writes: fields and checkpoints from the gathered particles, probes.csv and
  // summary.json from reduced values.
  const bool root = comm_->is_root();
  io::FieldWriter fields(out);
  double last_fields_t = -1.0;
  const std::vector<double>* walls_fx = has_walls_ ? &ghost_ws_.seg_fx : nullptr;
  const std::vector<double>* walls_fy = has_walls_ ? &ghost_ws_.seg_fy : nullptr;
  ProbeRecorder probes(case_, out);
  const auto& o = case_.output;
  auto write_fields = [&] {
    if (structure_) structure_->gather_element_state();  // the stresses need every element
    last_fields_t = t_;
    if (!decomp_.active()) {
      fields.write(s_, structure(), t_, step_, walls_fx, walls_fy);
      return;
    }
    decomp_.gather(s_, gathered_);
    if (root) fields.write(gathered_, structure(), t_, step_, walls_fx, walls_fy);
  };
  auto write_probes = [&] {
    if (root) probes.write();
  };
  try {
    if (opt.restart_dir) {
      load_checkpoint(*opt.restart_dir / "checkpoint.h5");
      fields.resume(frame_times_, frame_steps_, frame_counts_);
      if (root) {
        const std::size_t missing = fields.adopt_frames(*opt.restart_dir);
        if (missing > 0) {
          std::fprintf(stderr,
                       "ghostfsi: warning: %zu of the %zu field frames before the checkpoint are "
                       "not in %s/fields; fields.h5 in %s lists them but cannot open them\n",
                       missing, frame_times_.size(), opt.restart_dir->string().c_str(),
                       out.string().c_str());
        }
      }
      probes.resume(probe_rows_);
      last_fields_t = frame_times_.empty() ? -1.0 : frame_times_.back();
      // Rebin so probes and analysis see the restored order (binning is stable: no reorder).
      if (case_.has_fluid && !grid_.bin(s_.x.data(), s_.y.data(), s_.size())) {
        throw SimulationError("checkpoint holds a particle outside the domain");
      }
    } else {
      initialise();
      write_fields();
      probes.sample(*this);
      count_penetrations();
      next_fields_t_ = o.fields_every;
      next_probes_t_ = o.probes_every;
      next_checkpoint_t_ = o.checkpoint_every;
    }
    if (root) fields.remove_frames_after_last();  // of an earlier run into the same folder
    step_begin = step_;
    const bool tty = opt.progress && isatty(STDERR_FILENO);
    auto last_report = std::chrono::steady_clock::now();
    const auto loop0 = last_report;
    const std::int64_t step0 = step_;
    auto due = [&](double every, double next) { return every > 0.0 && t_ >= next * (1.0 - 1e-12); };
    while (!finished()) {
      step();
      if (case_.poiseuille && poiseuille_transient_error_ < 0.0 &&
          t_ >= case_.poiseuille->t_transient) {
        poiseuille_transient_error_ = poiseuille_error();  // at the first step past t_transient
        poiseuille_transient_t_ = t_;
      }
      const ScopedPass output_pass(timers_, PassTimers::output);
      bool wrote_fields = false;
      if (due(o.fields_every, next_fields_t_)) {
        write_fields();
        while (next_fields_t_ <= t_ * (1.0 + 1e-12)) next_fields_t_ += o.fields_every;
        wrote_fields = true;
      }
      const double probe_every = o.probes_every > 0.0 ? o.probes_every : o.fields_every;
      if (probe_every > 0.0 &&
          (o.probes_every > 0.0 ? due(o.probes_every, next_probes_t_) : wrote_fields)) {
        probes.sample(*this);
        count_penetrations();
        while (next_probes_t_ <= t_ * (1.0 + 1e-12)) next_probes_t_ += probe_every;
      }
      if (due(o.checkpoint_every, next_checkpoint_t_)) {
        while (next_checkpoint_t_ <= t_ * (1.0 + 1e-12)) next_checkpoint_t_ += o.checkpoint_every;
        frame_times_ = fields.times();
        frame_steps_ = fields.steps();
        frame_counts_ = fields.counts();
        probe_rows_ = probes.rows();
        write_probes();
        save_checkpoint(out / "checkpoint.h5");
      }
      if (opt.progress && root) {
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - last_report).count();
        if ((tty && since > 0.25) || since > 5.0 || finished()) {
          const double el = std::chrono::duration<double>(now - loop0).count();
          const double sps = el > 0.0 ? static_cast<double>(step_ - step0) / el : 0.0;
          const double eta =
              sps > 0.0 && dt_last_ > 0.0 ? (case_.time.t_end - t_) / dt_last_ / sps : 0.0;
          std::fprintf(stderr,
                       "%st = %.5g / %.5g s  step %lld  dt %.3e s  %.0f steps/s  ETA %.0f s%s",
                       tty ? "\r" : "", t_, case_.time.t_end, static_cast<long long>(step_),
                       dt_last_, sps, eta, tty ? "   " : "\n");
          last_report = now;
        }
      }
    }
    if (tty) std::fprintf(stderr, "\n");
    if (last_fields_t < t_) write_fields();
    if (probes.rows().empty() || probes.last_time() < t_) {
      probes.sample(*this);
      count_penetrations();
    }
    write_probes();
    frame_times_ = fields.times();
    frame_steps_ = fields.steps();
    frame_counts_ = fields.counts();
    probe_rows_ = probes.rows();
    save_checkpoint(out / "checkpoint.h5");
    summary.set("status", std::string("ok"));
    fill_common();
    add_analysis(summary);
    probes.add_analysis(summary);
    write_moments_line(out / "moments_line.csv");
    if (root) summary.write(out / "summary.json");
    return summary;
  } catch (const std::exception& e) {
    if (comm_->size() > 1) {
      // Perhaps on this rank alone: no collective call may follow. Rank 0 writes
      // summary.json, any other rank that fails summary_rank<r>.json (the program then stops
      // all ranks, src/app/main.cpp).
      summary.set("status", fmt::format("rank {}: {}", comm_->rank(), e.what()));
      summary.set("steps", step_);
      summary.set("t", t_);
      summary.set("ranks", static_cast<std::int64_t>(comm_->size()));
      summary.set("rebalances", static_cast<std::int64_t>(decomp_.rebalances()));
      summary.write(out / (comm_->is_root() ? std::string("summary.json")
                                            : fmt::format("summary_rank{}.json", comm_->rank())));
      throw;
    }
    summary.set("status", std::string(e.what()));
    fill_common();
    probes.write();
    summary.write(out / "summary.json");
    throw;
  }
}

}  // namespace ghostfsi
