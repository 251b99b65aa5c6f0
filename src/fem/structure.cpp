#include "fem/structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "case/case_error.hpp"

namespace ghostfsi::fem {

Structure::Structure(const StructureSpec& spec)
    : damping_(spec.damping), safety_(spec.safety), gravity_(spec.gravity) {
  if (!(spec.safety > 0.0 && spec.safety <= 1.0))
    throw std::invalid_argument("structure: safety factor must be in (0, 1]");
  if (spec.damping < 0.0) throw std::invalid_argument("structure: damping must be >= 0");
  std::vector<char> is_prescribed;
  std::vector<char> is_deformable;
  std::vector<int> quad_body;
  for (const auto& bs : spec.bodies) {
    // A hand-made mesh may come clockwise; the segments' orientation relies on CCW quads.
    Mesh mesh = bs.mesh;
    orient_counter_clockwise(mesh);
    validate(mesh);
    const int begin = static_cast<int>(X_.size());
    const int body = static_cast<int>(bodies_.size());
    for (const auto& b : bodies_) {
      if (b.name == bs.name) throw std::invalid_argument("structure: two bodies named " + bs.name);
    }
    bodies_.push_back({bs.name, bs.kind, begin, begin + mesh.num_nodes(), bs.motion});
    X_.insert(X_.end(), mesh.x.begin(), mesh.x.end());
    Y_.insert(Y_.end(), mesh.y.begin(), mesh.y.end());
    is_prescribed.resize(X_.size(), 0);
    is_deformable.resize(X_.size(), 0);
    for (auto q : mesh.quads) {
      for (int& n : q) n += begin;
      all_quads_.push_back(q);
      quad_body.push_back(body);
    }
    if (bs.kind == BodyKind::kDeformable) {
      blocks_.push_back(make_element_block(mesh, begin, bs.material, bs.enhanced_strain));
      for (int i = begin; i < begin + mesh.num_nodes(); ++i) is_deformable[i] = 1;
      for (int n : bs.clamped) {
        if (n < 0 || n >= mesh.num_nodes())
          throw std::invalid_argument("structure: clamped node out of range in " + bs.name);
        is_prescribed[begin + n] = 1;
      }
    } else {
      for (int i = begin; i < begin + mesh.num_nodes(); ++i) is_prescribed[i] = 1;
    }
    if (bs.wetted) {
      const auto segs = wetted_segments(mesh, bs.wetted_group, body, begin);
      segments_.insert(segments_.end(), segs.begin(), segs.end());
    }
    for (int i = begin; i < begin + mesh.num_nodes(); ++i) {
      if (is_prescribed[i]) {
        prescribed_.push_back(i);
        prescribed_body_.push_back(body);
      }
    }
  }
  const std::size_t n = X_.size();
  x_ = X_;
  y_ = Y_;
  vx_.assign(n, 0.0);
  vy_.assign(n, 0.0);
  ax_.assign(n, 0.0);
  ay_.assign(n, 0.0);
  mass_.assign(n, 0.0);
  fint_x_.assign(n, 0.0);
  fint_y_.assign(n, 0.0);
  fext_x_.assign(n, 0.0);
  fext_y_.assign(n, 0.0);
  for (const auto& b : blocks_) add_lumped_mass(b, X_, Y_, mass_);
  for (std::size_t i = 0; i < n; ++i) {
    // A node no element uses (a Gmsh geometry point) has no mass and stays where it is.
    if (is_deformable[i] && !is_prescribed[i] && mass_[i] > 0.0)
      free_.push_back(static_cast<int>(i));
  }
  if (spec.drop_buried_segments && bodies_.size() > 1) drop_buried_segments(quad_body);
  place_prescribed(0.0);
  if (has_deformable()) compute_internal_forces();
}

void Structure::drop_buried_segments(const std::vector<int>& quad_body) {
  // Once, at construction: a bounding-box test, then the exact point-in-quad inversion.
  std::vector<Segment> kept;
  for (const auto& s : segments_) {
    const double mx = 0.5 * (X_[s.a] + X_[s.b]), my = 0.5 * (Y_[s.a] + Y_[s.b]);
    bool buried = false;
    for (std::size_t q = 0; q < all_quads_.size() && !buried; ++q) {
      if (quad_body[q] == s.body) continue;
      std::array<double, 4> xe{}, ye{};
      for (int I = 0; I < 4; ++I) {
        xe[I] = X_[all_quads_[q][I]];
        ye[I] = Y_[all_quads_[q][I]];
      }
      const double tol = 1e-9 * (std::abs(xe[2] - xe[0]) + std::abs(ye[2] - ye[0]));
      if (mx < *std::min_element(xe.begin(), xe.end()) - tol ||
          mx > *std::max_element(xe.begin(), xe.end()) + tol ||
          my < *std::min_element(ye.begin(), ye.end()) - tol ||
          my > *std::max_element(ye.begin(), ye.end()) + tol) {
        continue;
      }
      double xi, eta;
      buried = natural_coordinates(xe, ye, mx, my, xi, eta, 1e-9);
    }
    if (!buried) kept.push_back(s);
  }
  segments_ = std::move(kept);
}

int Structure::num_elements() const {
  int n = 0;
  for (const auto& b : blocks_) n += static_cast<int>(b.quads.size());
  return n;
}

int Structure::body_index(const std::string& name) const {
  for (int b = 0; b < num_bodies(); ++b) {
    if (bodies_[b].name == name) return b;
  }
  throw std::invalid_argument("structure: no body named \"" + name + "\"");
}

std::array<double, 2> Structure::external_force_on(int body) const {
  std::array<double, 2> f{0.0, 0.0};
  for (int i = bodies_.at(body).node_begin; i < bodies_.at(body).node_end; ++i) {
    f[0] += fext_x_[i];
    f[1] += fext_y_[i];
  }
  return f;
}

void Structure::set_velocity(const std::vector<double>& vx, const std::vector<double>& vy) {
  for (int i : free_) {
    vx_[i] = vx[i];
    vy_[i] = vy[i];
  }
}

double Structure::critical_dt() const {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& b : blocks_) dt = std::min(dt, block_critical_dt(b, x_, y_));
  return safety_ * dt;
}

// Checks dt, places a rigid-only scene at t + dt (returning 0), or returns the sub-step count.
int Structure::substeps_for(double dt, double t) {
  if (!(dt > 0.0)) throw std::invalid_argument("structure: advance needs dt > 0");
  pending_h_ = 0.0;
  if (!has_deformable()) {
    place_prescribed(t + dt);
    last_substeps_ = 0;
    return 0;
  }
  last_substeps_ = std::max(1, static_cast<int>(std::ceil(dt / critical_dt() - 1e-12)));
  return last_substeps_;
}

void Structure::advance(double dt, double t) {
  // All sub-steps whole: no prediction for a coupled evaluation in between.
  const int n = substeps_for(dt, t);
  for (int k = 0; k < n; ++k) substep(dt / n, t + k * (dt / n));
}

void Structure::set_acceleration_average(int n_steps) {
  if (n_steps < 1) throw std::invalid_argument("structure: the acceleration average needs n >= 1");
  acceleration_steps_ = n_steps;
}

void Structure::begin_step(double dt, double t) {
  const int n = substeps_for(dt, t);
  if (n == 0) return;
  const double h = dt / n;
  for (int k = 0; k + 1 < n; ++k) substep(h, t + k * h);
  kick_drift(h, t + (n - 1) * h);
  pending_h_ = h;
  // Until end_step the nodes show their velocity at t + dt as predicted with the forces of t
  // (what the fluid's own evaluation extrapolates to); the half-step velocity is kept aside.
  vx_half_ = vx_;
  vy_half_ = vy_;
  final_kick(h);
  // The acceleration that last half kick applied, (f_ext(t) - f_int(t + dt)) / M + g, averaged
  // exponentially over the last acceleration_steps_ steps (see set_acceleration_average).
  const double two_over_h = 2.0 / h, w = 1.0 / acceleration_steps_;
  for (int i : free_) {
    ax_[i] += w * ((vx_[i] - vx_half_[i]) * two_over_h - ax_[i]);
    ay_[i] += w * ((vy_[i] - vy_half_[i]) * two_over_h - ay_[i]);
  }
}

void Structure::end_step() {
  if (pending_h_ > 0.0) {
    vx_.swap(vx_half_);
    vy_.swap(vy_half_);
    final_kick(pending_h_);
  }
  pending_h_ = 0.0;
}

// Central difference (1) in velocity-Verlet form: half kick, drift, forces, half kick. The
// damping force -c M v is explicit in the first half kick and implicit in the second, which
// keeps the scheme second order and unconditionally stable in c.
void Structure::substep(double h, double t) {
  kick_drift(h, t);
  final_kick(h);
}

void Structure::kick_drift(double h, double t) {
  const double gx = gravity_[0], gy = gravity_[1], c = damping_;
  for (int i : free_) {
    const double inv_m = 1.0 / mass_[i];
    vx_[i] += 0.5 * h * ((fext_x_[i] - fint_x_[i]) * inv_m + gx - c * vx_[i]);
    vy_[i] += 0.5 * h * ((fext_y_[i] - fint_y_[i]) * inv_m + gy - c * vy_[i]);
    x_[i] += h * vx_[i];
    y_[i] += h * vy_[i];
  }
  place_prescribed(t + h);
  compute_internal_forces();
}

void Structure::final_kick(double h) {
  const double gx = gravity_[0], gy = gravity_[1], c = damping_;
  const double damp = 1.0 / (1.0 + 0.5 * h * c);
  for (int i : free_) {
    const double inv_m = 1.0 / mass_[i];
    vx_[i] = (vx_[i] + 0.5 * h * ((fext_x_[i] - fint_x_[i]) * inv_m + gx)) * damp;
    vy_[i] = (vy_[i] + 0.5 * h * ((fext_y_[i] - fint_y_[i]) * inv_m + gy)) * damp;
  }
}

void Structure::place_prescribed(double t) {
  int last_body = -1;
  Pose pose{};
  for (std::size_t k = 0; k < prescribed_.size(); ++k) {
    const int b = prescribed_body_[k], i = prescribed_[k];
    if (b != last_body) {
      pose = pose_at(bodies_[b].motion, t);
      last_body = b;
    }
    const PointState s = place(bodies_[b].motion, pose, X_[i], Y_[i]);
    x_[i] = s.x;
    y_[i] = s.y;
    vx_[i] = s.vx;
    vy_[i] = s.vy;
    ax_[i] = s.ax;
    ay_[i] = s.ay;
  }
}

void Structure::compute_internal_forces() {
  ++passes_;
  const bool ok = comm_ ? distributed_internal_forces() : pass_(blocks_, x_, y_, fint_x_, fint_y_);
  if (!ok)
    throw SimulationError("structure: an element turned inside out (J <= 0); reduce the step");
}

std::vector<std::array<int, 4>> Structure::deformable_quads() const {
  std::vector<std::array<int, 4>> q;
  for (const auto& b : blocks_) q.insert(q.end(), b.quads.begin(), b.quads.end());
  return q;
}

void Structure::distribute(const parallel::Communicator& comm, const std::vector<int>& part) {
  if (part.size() != static_cast<std::size_t>(num_elements()))
    throw std::invalid_argument("structure: the partition does not fit the deformable elements");
  comm_ = &comm;
  local_blocks_.clear();
  local_index_.clear();
  std::size_t e_global = 0;
  for (const auto& b : blocks_) {
    ElementBlock lb = b;
    lb.quads.clear();
    lb.geo.clear();
    lb.alpha.clear();
    std::vector<int> idx;
    for (std::size_t e = 0; e < b.quads.size(); ++e, ++e_global) {
      if (part[e_global] != comm.rank()) continue;
      lb.quads.push_back(b.quads[e]);
      lb.geo.push_back(b.geo[e]);
      lb.alpha.push_back(b.alpha[e]);
      idx.push_back(static_cast<int>(e));
    }
    local_blocks_.push_back(std::move(lb));
    local_index_.push_back(std::move(idx));
  }
  deformable_ranges_.clear();
  std::size_t n = 1;  // + the flag of an inverted element
  for (const auto& body : bodies_) {
    if (body.kind != BodyKind::kDeformable) continue;
    deformable_ranges_.push_back({body.node_begin, body.node_end});
    n += 2 * static_cast<std::size_t>(body.node_end - body.node_begin);
  }
  reduce_.assign(n, 0.0);
  local_pass_.min_parallel_elements = pass_.min_parallel_elements;
}

int Structure::owned_elements() const {
  if (!comm_) return num_elements();
  int n = 0;
  for (const auto& b : local_blocks_) n += static_cast<int>(b.quads.size());
  return n;
}

// This rank's elements into zeroed nodal forces, then the sum over ranks: a shared node gets
// each rank's part, added in rank order (so not in the serial element order: round-off apart).
bool Structure::distributed_internal_forces() {
  for (const auto& r : deformable_ranges_) {
    std::fill(fint_x_.begin() + r[0], fint_x_.begin() + r[1], 0.0);
    std::fill(fint_y_.begin() + r[0], fint_y_.begin() + r[1], 0.0);
  }
  const bool ok = local_pass_(local_blocks_, x_, y_, fint_x_, fint_y_);
  std::size_t k = 0;
  for (const auto& r : deformable_ranges_) {
    for (int i = r[0]; i < r[1]; ++i) {
      reduce_[k++] = fint_x_[i];
      reduce_[k++] = fint_y_[i];
    }
  }
  reduce_[k] = ok ? 0.0 : 1.0;
  comm_->sum(reduce_.data(), reduce_.size());
  k = 0;
  for (const auto& r : deformable_ranges_) {
    for (int i = r[0]; i < r[1]; ++i) {
      fint_x_[i] = reduce_[k++];
      fint_y_[i] = reduce_[k++];
    }
  }
  return reduce_[k] == 0.0;
}

void Structure::gather_element_state() {
  if (!comm_) return;
  std::vector<double> all;
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    for (auto& a : blocks_[b].alpha) a.fill(0.0);
    for (std::size_t l = 0; l < local_index_[b].size(); ++l)
      blocks_[b].alpha[local_index_[b][l]] = local_blocks_[b].alpha[l];
    for (const auto& a : blocks_[b].alpha) all.insert(all.end(), a.begin(), a.end());
  }
  comm_->sum(all.data(), all.size());  // one rank holds each value, the others add zeros: exact
  std::size_t k = 0;
  for (auto& b : blocks_) {
    for (auto& a : b.alpha) {
      for (double& v : a) v = all[k++];
    }
  }
}

int Structure::add_point_probe(double px, double py) {
  for (const auto& q : all_quads_) {
    std::array<double, 4> xe{}, ye{};
    for (int I = 0; I < 4; ++I) {
      xe[I] = X_[q[I]];
      ye[I] = Y_[q[I]];
    }
    double xi, eta;
    if (natural_coordinates(xe, ye, px, py, xi, eta, 1e-9)) {
      probes_.push_back(
          {q, shape_functions(std::clamp(xi, -1.0, 1.0), std::clamp(eta, -1.0, 1.0))});
      return static_cast<int>(probes_.size()) - 1;
    }
  }
  throw std::invalid_argument("structure: probe point lies in no element");
}

std::array<double, 2> Structure::displacement_at(int probe) const {
  const Probe& p = probes_.at(probe);
  std::array<double, 2> u{0.0, 0.0};
  for (int I = 0; I < 4; ++I) {
    u[0] += p.N[I] * (x_[p.nodes[I]] - X_[p.nodes[I]]);
    u[1] += p.N[I] * (y_[p.nodes[I]] - Y_[p.nodes[I]]);
  }
  return u;
}

double Structure::kinetic_energy() const {
  double e = 0.0;
  for (int i : free_) e += 0.5 * mass_[i] * (vx_[i] * vx_[i] + vy_[i] * vy_[i]);
  return e;
}

double Structure::strain_energy() const {
  double e = 0.0;
  for (const auto& b : blocks_) e += block_strain_energy(b, x_, y_);
  return e;
}

void Structure::nodal_cauchy_stress(std::vector<double>& sxx, std::vector<double>& syy,
                                    std::vector<double>& sxy) const {
  const std::size_t n = x_.size();
  sxx.assign(n, 0.0);
  syy.assign(n, 0.0);
  sxy.assign(n, 0.0);
  std::vector<double> w(n, 0.0);
  for (const auto& b : blocks_) add_nodal_cauchy_stress(b, x_, y_, sxx, syy, sxy, w);
  for (std::size_t i = 0; i < n; ++i) {
    if (w[i] > 0.0) {
      sxx[i] /= w[i];
      syy[i] /= w[i];
      sxy[i] /= w[i];
    }
  }
}

bool Structure::moves() const {
  for (int b = 0; b < num_bodies(); ++b) {
    if (body_moves(b)) return true;
  }
  return false;
}

bool Structure::body_is_rigid(int b) const {
  return bodies_[b].kind == BodyKind::kRigid;
}

bool Structure::body_moves(int b) const {
  const Body& body = bodies_[b];
  return body.kind != BodyKind::kRigid || body.motion.kind != MotionKind::kFixed;
}

std::vector<double> Structure::state() const {
  std::vector<double> out;
  for (const auto* v : {&x_, &y_, &vx_, &vy_, &fint_x_, &fint_y_}) {
    out.insert(out.end(), v->begin(), v->end());
  }
  for (const auto& b : blocks_) {
    for (const auto& a : b.alpha) out.insert(out.end(), a.begin(), a.end());
  }
  // Last, so a checkpoint written before they were kept still loads (they restart from zero).
  out.insert(out.end(), ax_.begin(), ax_.end());
  out.insert(out.end(), ay_.begin(), ay_.end());
  return out;
}

void Structure::set_state(const std::vector<double>& state) {
  std::size_t expected = 6 * x_.size();
  for (const auto& b : blocks_) expected += 4 * b.alpha.size();
  const bool with_acceleration = state.size() == expected + 2 * x_.size();
  if (state.size() != expected && !with_acceleration) {
    throw std::invalid_argument("structure: the checkpoint holds a different mesh (" +
                                std::to_string(state.size()) + " values, expected " +
                                std::to_string(expected + 2 * x_.size()) + ")");
  }
  auto it = state.begin();
  for (auto* v : {&x_, &y_, &vx_, &vy_, &fint_x_, &fint_y_}) {
    std::copy(it, it + static_cast<std::ptrdiff_t>(v->size()), v->begin());
    it += static_cast<std::ptrdiff_t>(v->size());
  }
  for (auto& b : blocks_) {
    for (auto& a : b.alpha) {
      std::copy(it, it + 4, a.begin());
      it += 4;
    }
  }
  for (auto* v : {&ax_, &ay_}) {
    if (with_acceleration) {
      std::copy(it, it + static_cast<std::ptrdiff_t>(v->size()), v->begin());
      it += static_cast<std::ptrdiff_t>(v->size());
    } else {
      std::fill(v->begin(), v->end(), 0.0);
    }
  }
  for (std::size_t b = 0; b < local_blocks_.size(); ++b) {
    for (std::size_t l = 0; l < local_index_[b].size(); ++l)
      local_blocks_[b].alpha[l] = blocks_[b].alpha[local_index_[b][l]];
  }
}

}  // namespace ghostfsi::fem
