// The time loop of a scene: kick-drift-kick with one rate evaluation per step.
//
// Time levels (the fluid and the structure see the same t; the structure's half kicks bracket
// the fluid's, see Simulation::step):
//   state (x, v, rho) at t_n, rates (a, drho) evaluated at t_n;
//   v, rho += dt/2 rates_n;  x += dt v + dx_shift            -> x at t_{n+1}
//   rates_{n+1} from (x_{n+1}, v and rho extrapolated to t_{n+1})
//   v, rho += dt/2 rates_{n+1}                                 -> state at t_{n+1}
// The scheme is second order and needs one pair pass per step; the extrapolated velocity
// only enters the viscous and artificial-viscosity terms.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "boundary/ghost_pass.hpp"
#include "boundary/mirror_pass.hpp"
#include "boundary/open_boundary.hpp"
#include "boundary/wall_segments.hpp"
#include "case/case.hpp"
#include "fem/structure.hpp"
#include "ghostfsi/parallel/cell_grid.hpp"
#include "ghostfsi/parallel/communicator.hpp"
#include "integrator/fluid_decomposition.hpp"
#include "integrator/pass_timers.hpp"
#include "io/summary.hpp"
#include "sph/fluid_model.hpp"
#include "sph/fluid_pass.hpp"
#include "sph/fluid_state.hpp"

namespace ghostfsi {

struct RunOptions {
  std::filesystem::path out_dir;
  std::optional<std::filesystem::path> restart_dir;
  bool progress = true;
};

class Simulation {
 public:
  explicit Simulation(Case c);
  // On the ranks of comm: the fluid in slabs along x, the structure replicated with its
  // internal forces split by a METIS partition (a single rank: exactly the serial solver).
  Simulation(Case c, const parallel::Communicator& comm);

  void initialise();  // rates at t = 0
  void step();        // one time step; throws SimulationError on NaN or a lost particle
  [[nodiscard]] bool finished() const;

  // The whole run with outputs, checkpoints and the summary (also written on failure).
  io::Summary run(const RunOptions& options);

  [[nodiscard]] const Case& scene_case() const { return case_; }
  [[nodiscard]] const sph::FluidState& fluid() const { return s_; }
  [[nodiscard]] sph::FluidState& fluid() { return s_; }
  [[nodiscard]] double time() const { return t_; }
  [[nodiscard]] std::int64_t steps() const { return step_; }
  [[nodiscard]] double next_dt() const { return dt_next_; }
  [[nodiscard]] const parallel::CellGrid& grid() const { return grid_; }
  [[nodiscard]] bool has_fluid() const { return case_.has_fluid; }
  [[nodiscard]] const fem::Structure* structure() const {
    return structure_ ? &*structure_ : nullptr;
  }
  [[nodiscard]] bool has_walls() const { return has_walls_; }
  [[nodiscard]] const boundary::WallSegments& walls() const { return walls_; }
  // Force of the fluid on each wetted segment at the last evaluation (N per unit depth).
  [[nodiscard]] const std::vector<double>& segment_force_x() const { return ghost_ws_.seg_fx; }
  [[nodiscard]] const std::vector<double>& segment_force_y() const { return ghost_ws_.seg_fy; }
  // Of it the viscous term (9); the rest is pressure (and artificial viscosity (8)).
  [[nodiscard]] const std::vector<double>& segment_viscous_force_x() const {
    return ghost_ws_.seg_viscous_fx;
  }
  [[nodiscard]] const std::vector<double>& segment_viscous_force_y() const {
    return ghost_ws_.seg_viscous_fy;
  }
  [[nodiscard]] const boundary::GhostWorkspace& ghost_workspace() const { return ghost_ws_; }
  [[nodiscard]] const boundary::OpenBoundaries& open_boundaries() const { return open_; }
  // Handle of the structure point probe of case probe k (-1 for a fluid probe).
  [[nodiscard]] int structure_probe(std::size_t k) const { return structure_probes_[k]; }

  // Wall seconds per pass since construction (pass_timers.hpp), this rank's.
  [[nodiscard]] const PassTimers& pass_timers() const { return timers_; }

  // Sums over every rank's particles (collective calls in a run on several ranks).
  [[nodiscard]] std::array<double, 2> momentum() const;
  [[nodiscard]] double kinetic_energy() const;
  [[nodiscard]] double fluid_mass() const;      // kg per metre of span
  [[nodiscard]] double momentum_scale() const;  // sum m |v|, to make momentum errors relative
  [[nodiscard]] const parallel::Communicator& communicator() const { return *comm_; }
  [[nodiscard]] const FluidDecomposition& decomposition() const { return decomp_; }
  // For what needs a point's whole neighbourhood with its ghosts (the kernel moments): on one
  // rank the state and its grid; on several, every rank's particles gathered on rank 0 and
  // sorted into a grid of their own (collective; false on the other ranks).
  bool whole_fluid(const parallel::CellGrid*& grid, const sph::FluidState*& state) const;
  // The largest momentum residual (27) of any evaluation so far (scenes with walls).
  [[nodiscard]] double momentum_residual_max() const { return momentum_residual_max_; }

  // The metrics the case's analysis blocks ask for, evaluated on the current state.
  void add_analysis(io::Summary& s) const;
  // Relative L2 error of the velocity against the Poiseuille or Couette series at the current time.
  [[nodiscard]] double poiseuille_error() const;
  void write_moments_line(const std::filesystem::path& file) const;
  template <class Self, class Arrays, class Scalars>
  static void visit_checkpoint(Self& self, Arrays&& arrays, Scalars&& scalars);
  // M0 of (17) at sorted particle i on the current state, ghosts or mirror particles included.
  [[nodiscard]] double zeroth_moment(std::uint32_t i) const;

  // Checkpoint of everything the next step depends on, and its inverse.
  // On several ranks both are collective; rank 0 writes one file from the gathered particles.
  void save_checkpoint(const std::filesystem::path& file);
  void load_checkpoint(const std::filesystem::path& file);

 private:
  void advance_fluid(double dt);
  void setup_walls();
  void check_wall_density() const;
  void apply_segment_forces_to_structure();
  void evaluate_rates(double dt);
  // (grad v) dr for the displacement (12) just evaluated, if the case asks for it.
  void correct_shift_velocity(const sph::PairInputs& in);
  // Each owned particle's cost for the slab cuts: parallel.near_wall_weight in a cell near a
  // wall, 1 elsewhere; empty (cut by count) in a scene without walls.
  const std::vector<double>& slab_cost();
  void update_pressure_and_limits();
  [[nodiscard]] double stable_dt() const;
  [[nodiscard]] double momentum_residual() const;
  void count_penetrations();
  void check_supported_across_ranks() const;
  void check_open_boundaries_on_one_rank();
  void write_checkpoint_file(const std::filesystem::path& file) const;
  void detach_halo();
  [[nodiscard]] double m0_max_error_across_ranks() const;

  Case case_;
  const parallel::Communicator* comm_;
  FluidDecomposition decomp_;  // inactive on one rank
  std::optional<fem::Structure> structure_;
  std::vector<int> structure_probes_;
  // Walls: the structure's wetted segments as the fluid sees them.
  bool has_walls_ = false;
  bool walls_move_ = false;
  bool mirror_walls_ = false;  // boundary.method = "mirror": mirror_pass instead of ghost_pass
  std::vector<boundary::Slip> slip_of_body_;
  boundary::OpenBoundaries open_;
  boundary::WallSegments walls_;
  boundary::GhostSettings ghost_settings_;
  boundary::GhostWorkspace ghost_ws_;
  sph::FluidPassScratch fluid_scratch_;
  std::vector<double> p_eval_, shift_factor_;
  sph::FluidModel model_;
  parallel::CellGrid grid_;
  sph::FluidState s_;
  // Per-step scratch in sorted order: evaluation velocity and density, 1/rho, m/rho, p/rho^2.
  std::vector<double> vxe_, vye_, rhoe_, inv_rho_, vol_, p_over_rho2_;
  // fluid.sum_at_walls: which supports reach a wall, and each particle's own share in (7).
  std::vector<std::uint8_t> wall_reach_;
  std::vector<double> own_p_share_;
  // (grad v) dr of the displacement of the evaluation, for its step's last kick.
  std::vector<double> shift_dvx_, shift_dvy_;
  sph::PermuteScratch reorder_scratch_;
  std::vector<double> cost_;       // slab_cost()
  sph::FluidState gathered_;       // rank 0's copy of every rank's particles, for output
  mutable sph::FluidState whole_;  // whole_fluid()
  mutable sph::PermuteScratch whole_scratch_;
  mutable parallel::CellGrid whole_grid_;

  PassTimers timers_;
  double t_ = 0.0;
  double dt_next_ = 0.0;
  double dt_last_ = 0.0;
  std::int64_t step_ = 0;
  double v_max_ = 0.0;
  double a_max_ = 0.0;
  double kinetic_energy_0_ = 0.0;
  double poiseuille_transient_error_ = -1.0;  // < 0 until t_transient is reached
  double poiseuille_transient_t_ = 0.0;
  double momentum_residual_max_ = 0.0;  // over every evaluation
  double penetrations_ = 0.0;           // particles inside a body, summed over probe samples

  // Output bookkeeping that a restart must continue.
  double next_fields_t_ = 0.0, next_probes_t_ = 0.0, next_checkpoint_t_ = 0.0;
  std::vector<double> frame_times_;
  std::vector<std::int64_t> frame_steps_, frame_counts_;
  std::vector<double> probe_rows_;  // flattened rows of probes.csv
};

}  // namespace ghostfsi
