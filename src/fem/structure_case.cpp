#include "fem/structure_case.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "fem/gmsh_reader.hpp"
#include "fem/meshers.hpp"
#include "fem/selection.hpp"

namespace ghostfsi::fem {
namespace {

int count(const Table& t, std::string_view key, std::string_view what) {
  const auto n = t.integer(key, what);
  if (n < 1 || n > 1000000)
    t.fail(key, "must be a whole number from 1 to 1e6 (" + std::string(what) + ")");
  return static_cast<int>(n);
}

Mesh parse_mesh(const Table& b) {
  const std::string kind = b.choice(
      "mesh", "", {"rectangle", "turek_hron_bar", "ring", "channel_wall", "gmsh"}, "body mesh");
  try {
    if (kind == "rectangle") {
      return rectangle_mesh(b.vec2("origin", "lower-left corner, m"), b.positive("lx", "length, m"),
                            b.positive("ly", "height, m"), count(b, "nx", "elements along x"),
                            count(b, "ny", "elements along y"),
                            b.number_or("angle", 0.0, "rotation about the corner, rad"));
    }
    if (kind == "turek_hron_bar") {
      return turek_hron_bar_mesh(count(b, "nx", "elements along the bar"),
                                 count(b, "ny", "elements through the thickness"));
    }
    if (kind == "ring") {
      const auto c = b.vec2("center", "ring centre, m");
      const double r_in = b.positive("r_in", "inner radius, m");
      const double r_out = b.positive("r_out", "outer radius, m");
      if (r_out <= r_in) b.fail("r_out", "must be larger than r_in");
      return ring_mesh(c, r_in, r_out, count(b, "n_theta", "elements around"),
                       count(b, "n_r", "elements through the wall"));
    }
    if (kind == "channel_wall") {
      const auto p0 = b.vec2("p0", "start of the wetted face, m");
      const auto p1 = b.vec2("p1", "end of the wetted face, m");
      const double thickness = b.positive("thickness", "wall thickness, m");
      if (!b.has("segment_min") && !b.has("segment_max") && !b.has("seed")) {
        return channel_wall_mesh(p0, p1, thickness, count(b, "n_along", "elements along the wall"),
                                 count(b, "n_across", "elements through the wall"));
      }
      // Elements of random lengths along the wall (issue 4: element size need not match dx).
      if (b.has("n_along")) {
        b.fail("n_along",
               "give either n_along (equal elements) or segment_min, segment_max and seed "
               "(random lengths), not both");
      }
      const double lmin = b.positive("segment_min", "shortest element along the wall, m");
      const double lmax = b.positive("segment_max", "longest element along the wall, m");
      if (lmax < 2.0 * lmin) {
        b.fail("segment_max",
               "must be at least 2 x segment_min, so that a rest just longer than segment_max "
               "can still be cut into pieces within the bounds");
      }
      const auto seed = b.integer("seed", "seed of the element lengths (same seed, same mesh)");
      if (seed < 0) b.fail("seed", "must be a whole number >= 0");
      const double len = std::hypot(p1[0] - p0[0], p1[1] - p0[1]);
      if (len < lmin) b.fail("segment_min", "is longer than the wall |p1 - p0|");
      return channel_wall_mesh(p0, p1, thickness,
                               random_cuts(len, lmin, lmax, static_cast<std::uint64_t>(seed)),
                               count(b, "n_across", "elements through the wall"));
    }
    const std::string file = b.string("file", "Gmsh .msh file, relative to the case file");
    const std::filesystem::path p = std::filesystem::path(file).is_absolute()
                                        ? std::filesystem::path(file)
                                        : std::filesystem::path(b.file()).parent_path() / file;
    return read_gmsh_file(p.string());
  } catch (const std::invalid_argument& e) {
    b.fail("mesh", e.what());
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const CaseError*>(&e)) throw;
    b.fail("file", e.what());
  }
}

MaterialSpec parse_material(const Table& b) {
  MaterialSpec m;
  const std::string model =
      b.choice("material", "saint_venant_kirchhoff",
               {"saint_venant_kirchhoff", "neo_hookean", "linear_elastic"}, "material law");
  m.model = model == "neo_hookean"      ? MaterialModel::kNeoHookean
            : model == "linear_elastic" ? MaterialModel::kLinearElastic
                                        : MaterialModel::kSaintVenantKirchhoff;
  m.rho = b.positive("rho", "solid density, kg/m^3");
  m.young = b.positive("E", "Young's modulus, Pa");
  m.poisson = b.number("nu", "Poisson's ratio");
  if (!(m.poisson > -1.0 && m.poisson < 0.5)) b.fail("nu", "Poisson's ratio must be in (-1, 0.5)");
  return m;
}

std::vector<int> parse_clamp(const Table& b, const Mesh& mesh) {
  std::vector<int> nodes;
  const auto clamp = b.table("clamp");
  if (!clamp) return nodes;
  bool any = false;
  if (const auto c = clamp->table("circle")) {
    nodes = merge_nodes(nodes, nodes_in_circle(mesh, c->vec2("center", "circle centre, m"),
                                               c->positive("radius", "circle radius, m")));
    any = true;
  }
  if (const auto box = clamp->table("box")) {
    nodes = merge_nodes(nodes, nodes_in_box(mesh, box->vec2("min", "lower corner, m"),
                                            box->vec2("max", "upper corner, m")));
    any = true;
  }
  if (clamp->has("group")) {
    try {
      nodes = merge_nodes(nodes, nodes_in_group(mesh, clamp->string("group", "mesh group name")));
    } catch (const std::invalid_argument& e) {
      clamp->fail("group", e.what());
    }
    any = true;
  }
  if (!any) b.fail("clamp", "give circle = {center, radius}, box = {min, max} or group = \"name\"");
  if (nodes.empty()) b.fail("clamp", "selects no node of the mesh");
  return nodes;
}

RigidMotion parse_motion(const Table& b) {
  RigidMotion m;
  const auto t = b.table("motion");
  if (!t) return m;
  const std::string kind =
      t->choice("kind", "fixed", {"fixed", "constant_velocity", "sinusoidal", "sliding"},
                "prescribed motion");
  m.pivot = t->vec2_or("pivot", {0.0, 0.0}, "rotation centre at t = 0, m");
  if (kind == "constant_velocity") {
    m.kind = MotionKind::kConstantVelocity;
    m.velocity = t->vec2_or("velocity", {0.0, 0.0}, "translation velocity, m/s");
    m.omega = t->number_or("omega", 0.0, "angular velocity about the pivot, rad/s");
  } else if (kind == "sliding") {
    m.kind = MotionKind::kSliding;
    m.velocity = t->vec2("velocity", "surface velocity of the sliding wall, m/s");
  } else if (kind == "sinusoidal") {
    m.kind = MotionKind::kSinusoidal;
    m.amplitude = t->vec2_or("amplitude", {0.0, 0.0}, "translation amplitude, m");
    m.angle_amplitude = t->number_or("angle_amplitude", 0.0, "rotation amplitude, rad");
    m.frequency = t->positive("frequency", "oscillation frequency, Hz");
    m.phase = t->number_or("phase", 0.0, "phase at t = 0, rad");
  }
  return m;
}

}  // namespace

StructureSpec parse_structure(const Table& s) {
  StructureSpec spec;
  spec.damping = s.non_negative_or("damping", 0.0, "mass-proportional damping coefficient, 1/s");
  spec.safety = s.positive_or("safety", 0.8, "fraction of the critical time step");
  if (spec.safety > 1.0) s.fail("safety", "must not exceed 1 (the stability limit)");
  spec.gravity =
      s.vec2_or("gravity", {0.0, 0.0}, "body force per unit mass on the structure, m/s^2");
  spec.drop_buried_segments = s.boolean_or("drop_buried_segments", true,
                                           "drop wetted segments that lie inside another body");
  const auto bodies = s.tables("body");
  if (bodies.empty()) s.fail("body", "a [structure] needs at least one [[structure.body]]");
  for (const auto& b : bodies) {
    BodySpec body;
    body.name = b.string("name", "body name, used by probes and output");
    for (const auto& other : spec.bodies) {
      if (other.name == body.name) b.fail("name", "another body already has this name");
    }
    body.kind = b.choice("kind", "deformable", {"deformable", "rigid"}, "body kind") == "rigid"
                    ? BodyKind::kRigid
                    : BodyKind::kDeformable;
    body.mesh = parse_mesh(b);
    if (body.kind == BodyKind::kDeformable) {
      body.material = parse_material(b);
      body.clamped = parse_clamp(b, body.mesh);
    }
    body.motion = parse_motion(b);
    body.wetted = b.boolean_or("wetted", false, "whether its surface meets the fluid");
    body.wetted_group = b.string_or("wetted_group", "", "edge group of the wetted surface");
    if (!body.wetted_group.empty() && !body.mesh.edge_groups.count(body.wetted_group))
      b.fail("wetted_group", "the mesh has no edge group of this name");
    spec.bodies.push_back(std::move(body));
  }
  return spec;
}

}  // namespace ghostfsi::fem
