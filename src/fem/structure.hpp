// All structural bodies of a scene, deformable and rigid, advanced by explicit central
// differences: M a + f_int = f_ext (1), f_int from the element stresses (2), f_ext = body
// force + the caller's nodal forces (3). Nodal data are structure-of-arrays over all bodies.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "fem/element_block.hpp"
#include "fem/internal_force.hpp"
#include "fem/segments.hpp"
#include "fem/structure_spec.hpp"
#include "ghostfsi/parallel/communicator.hpp"

namespace ghostfsi::fem {

class Structure {
 public:
  explicit Structure(const StructureSpec& spec);

  // Stable central-difference step on the current configuration, times the safety factor
  // (infinity when there is no deformable body).
  [[nodiscard]] double critical_dt() const;
  // Advances from t to t + dt in n = ceil(dt / critical_dt()) equal sub-steps, holding the
  // caller's external nodal forces constant. Rigid-only scenes just place their nodes.
  void advance(double dt, double t);
  // The same step in two parts, for a coupling that sees one time: begin_step runs the
  // sub-steps but the last in full and the last up to its drift (half kick with the current
  // external forces, drift to t + dt, internal forces there); the caller then sets the
  // external forces at t + dt (the fluid evaluated against the moved walls) and end_step
  // gives the last half kick with them. advance() gives the same state without the split. Between
  // the two, vx() and vy() are the velocities at t + dt predicted with the old external forces,
  // and ax(), ay() the accelerations that prediction used.
  void begin_step(double dt, double t);
  void end_step();

  // External nodal forces (N per unit depth) for the coming advance; the caller resets them.
  std::vector<double>& fext_x() { return fext_x_; }
  std::vector<double>& fext_y() { return fext_y_; }

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& y() const { return y_; }
  const std::vector<double>& x0() const { return X_; }
  const std::vector<double>& y0() const { return Y_; }
  const std::vector<double>& vx() const { return vx_; }
  const std::vector<double>& vy() const { return vy_; }
  // Nodal accelerations: a prescribed node's from its motion at the time it was last placed; a
  // free node's as predicted by begin_step, averaged exponentially over the last n steps
  // (set_acceleration_average; zero before the first step). They are what the ghost pressure
  // takes, and the average is there for it: with the raw prediction (n = 1) the FSI2 bar's
  // surface nodes and the fluid beside them grew together: at dx = 0.01 the lift's step-to-step
  // noise went from 48 to 1 490 N/m within 0.4 s, then an element inverted.
  void set_acceleration_average(int n_steps);
  const std::vector<double>& ax() const { return ax_; }
  const std::vector<double>& ay() const { return ay_; }
  const std::vector<double>& mass() const { return mass_; }
  const std::vector<Segment>& segments() const { return segments_; }
  // Geometry of segment s on the current configuration (outward = into the fluid).
  [[nodiscard]] std::array<double, 2> segment_midpoint(int s) const {
    return fem::segment_midpoint(segments_[s], x_, y_);
  }
  [[nodiscard]] std::array<double, 2> segment_normal(int s) const {
    return fem::segment_normal(segments_[s], x_, y_);
  }
  [[nodiscard]] double segment_length(int s) const {
    return fem::segment_length(segments_[s], x_, y_);
  }
  // Velocity at parameter u in [0, 1] from node a to node b.
  [[nodiscard]] std::array<double, 2> segment_velocity(int s, double u) const {
    return fem::segment_velocity(segments_[s], u, vx_, vy_);
  }
  // Initial velocities (tests, initial conditions); only free deformable nodes keep them.
  void set_velocity(const std::vector<double>& vx, const std::vector<double>& vy);

  [[nodiscard]] bool has_deformable() const { return !blocks_.empty(); }
  // True when any node can move: a deformable body or a rigid body with a prescribed motion.
  [[nodiscard]] bool moves() const;
  // Body b deforms or follows a prescribed motion.
  [[nodiscard]] bool body_moves(int b) const;
  [[nodiscard]] bool body_is_rigid(int b) const;
  [[nodiscard]] int num_nodes() const { return static_cast<int>(x_.size()); }
  [[nodiscard]] int num_elements() const;  // deformable elements
  [[nodiscard]] int num_bodies() const { return static_cast<int>(bodies_.size()); }
  // Sum of the caller's external nodal forces on one body: with the fluid's segment forces in
  // fext this is the body's drag and lift (N per unit depth), rigid or deformable.
  [[nodiscard]] std::array<double, 2> external_force_on(int body) const;
  [[nodiscard]] int body_index(const std::string& name) const;  // throws if unknown
  // Global id of node `local` of body `body`.
  [[nodiscard]] int global_node(int body, int local) const {
    return bodies_[body].node_begin + local;
  }

  // A material point, given in the reference configuration, located once in its element.
  int add_point_probe(double x0, double y0);
  [[nodiscard]] std::array<double, 2> displacement_at(int probe) const;

  [[nodiscard]] double kinetic_energy() const;
  [[nodiscard]] double strain_energy() const;
  // Area-weighted nodal average of the element Cauchy stress (output only; allocates).
  void nodal_cauchy_stress(std::vector<double>& sxx, std::vector<double>& syy,
                           std::vector<double>& sxy) const;

  // Every quad of every body (global node ids), for output.
  [[nodiscard]] const std::vector<std::array<int, 4>>& quads() const { return all_quads_; }
  // Everything the next advance depends on (positions, velocities, internal forces, enhanced
  // parameters), flattened for a checkpoint; set_state restores it bit for bit.
  [[nodiscard]] std::vector<double> state() const;
  void set_state(const std::vector<double>& state);

  // Splits the internal-force pass (2) among the ranks of comm: this rank computes the
  // elements whose entry of part (one per deformable element, in the order of
  // deformable_quads()) is its rank, and the nodal forces, shared nodes included, are summed
  // over the ranks. Every rank still holds and advances the whole structure, so the rest of
  // the solver sees no difference. Never called in a single-rank run.
  void distribute(const parallel::Communicator& comm, const std::vector<int>& part);
  [[nodiscard]] bool distributed() const { return comm_ != nullptr; }
  // Every deformable quad (global node ids), blocks in order: the graph METIS partitions.
  [[nodiscard]] std::vector<std::array<int, 4>> deformable_quads() const;
  // Brings the enhanced-strain parameters of every element to every rank; call before
  // state(), strain_energy() or nodal_cauchy_stress() in a distributed run (a no-op otherwise).
  void gather_element_state();
  [[nodiscard]] int owned_elements() const;  // elements this rank computes

  [[nodiscard]] long internal_force_passes() const { return passes_; }
  // Element count from which the internal-force pass uses all OpenMP threads (default 512).
  void set_min_parallel_elements(int n) { pass_.min_parallel_elements = n; }
  [[nodiscard]] int last_substeps() const { return last_substeps_; }
  [[nodiscard]] double safety() const { return safety_; }

 private:
  struct Body {
    std::string name;
    BodyKind kind;
    int node_begin, node_end;
    RigidMotion motion;
  };
  struct Probe {
    std::array<int, 4> nodes;
    std::array<double, 4> N;
  };
  int substeps_for(double dt, double t);
  void substep(double h, double t);
  void kick_drift(double h, double t);  // first half kick and drift of a sub-step
  void final_kick(double h);            // its second half kick
  void place_prescribed(double t);
  void compute_internal_forces();
  void drop_buried_segments(const std::vector<int>& quad_body);
  bool distributed_internal_forces();

  std::vector<Body> bodies_;
  std::vector<ElementBlock> blocks_;
  InternalForcePass pass_;
  std::vector<double> X_, Y_, x_, y_, vx_, vy_, ax_, ay_, mass_;
  std::vector<double> fint_x_, fint_y_, fext_x_, fext_y_;
  std::vector<int> free_;        // deformable nodes integrated in time
  std::vector<int> prescribed_;  // clamped and rigid nodes, placed from their body's motion
  std::vector<int> prescribed_body_;
  std::vector<Segment> segments_;
  std::vector<Probe> probes_;
  std::vector<std::array<int, 4>> all_quads_;  // for probe location, every body
  double damping_, safety_;
  std::array<double, 2> gravity_;
  long passes_ = 0;
  int last_substeps_ = 0;
  int acceleration_steps_ = 1;
  double pending_h_ = 0.0;                 // the sub-step begin_step left open for end_step
  std::vector<double> vx_half_, vy_half_;  // its half-step velocities
  // Distributed internal forces (distribute()): this rank's elements of each block, their
  // index in the block, the deformable node ranges that are summed, and the sum's buffer.
  const parallel::Communicator* comm_ = nullptr;
  std::vector<ElementBlock> local_blocks_;
  std::vector<std::vector<int>> local_index_;
  std::vector<std::array<int, 2>> deformable_ranges_;
  InternalForcePass local_pass_;
  std::vector<double> reduce_;
};

}  // namespace ghostfsi::fem
