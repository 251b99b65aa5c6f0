#include "fem/structure_case.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "fem/gmsh_reader.hpp"
#include "fem/meshers.hpp"
#include "fem/naca.hpp"
#include "fem/selection.hpp"

namespace ghostfsi::fem {
namespace {

int count(const Table& t, std::string_view key, std::string_view what) {
  const auto n = t.integer(key, what);
  if (n < 1 || n > 1000000)
    t.fail(key, "must be a whole number from 1 to 1e6 (" + std::string(what) + ")");
  return static_cast<int>(n);
}

Mesh parse_naca_mesh(const Table& b) {
  const geometry::NacaGeometry g = parse_naca_geometry(b);
  NacaMeshOptions o;
  const auto layers = b.integer_or("layers", 1, "rows of elements under the surface");
  if (layers < 1 || layers > 50) b.fail("layers", "must be a whole number from 1 to 50");
  o.layers = static_cast<int>(layers);
  // Square-ish elements by default: the band is as deep as an element is long, per layer.
  o.layer_thickness =
      b.positive_or("layer_thickness", o.layers * g.element_size,
                    "depth of the element band under the surface, m (default layers x "
                    "element_size)");
  const double t_abs = g.profile.t * g.profile.chord;
  if (o.layer_thickness >= 0.25 * t_abs) {
    b.fail("layer_thickness", fmt::format("must be below a quarter of the profile's thickness "
                                          "t x chord = {:.6g} m; lower it or layers",
                                          t_abs));
  }
  return naca_mesh(g, o);
}

Mesh parse_mesh(const Table& b) {
  const std::string kind =
      b.choice("mesh", "", {"rectangle", "turek_hron_bar", "ring", "channel_wall", "naca", "gmsh"},
               "body mesh");
  try {
    if (kind == "naca") return parse_naca_mesh(b);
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

geometry::NacaGeometry parse_naca_geometry(const Table& t) {
  geometry::NacaGeometry g;
  const bool by_code = t.has("code");
  const bool by_numbers = t.has("camber") || t.has("camber_position") || t.has("thickness_ratio");
  if (by_code == by_numbers) {
    t.fail("code",
           "give either code = \"5515\" or camber, camber_position and thickness_ratio "
           "(fractions of the chord), not both and not neither");
  }
  if (by_code) {
    try {
      g.profile = geometry::naca_from_code(t.string("code", "NACA 4-digit code, e.g. \"5515\""));
    } catch (const std::invalid_argument& e) {
      t.fail("code", e.what());
    }
  } else {
    g.profile.m = t.number_or("camber", 0.0, "maximum camber m, fraction of the chord");
    g.profile.p =
        t.number_or("camber_position", 0.0, "chordwise position p of the maximum camber, 0-1");
    g.profile.t = t.number("thickness_ratio", "maximum thickness t, fraction of the chord");
    if (!(g.profile.t > 0.0 && g.profile.t <= 0.4))
      t.fail("thickness_ratio", "must lie in (0, 0.4], e.g. 0.15 for 15 % of the chord");
    if (!(g.profile.m >= 0.0 && g.profile.m < 0.1))
      t.fail("camber", "must lie in [0, 0.1), e.g. 0.05 for 5 % of the chord");
    if (g.profile.m > 0.0 && !(g.profile.p > 0.0 && g.profile.p < 1.0))
      t.fail("camber_position", "must lie in (0, 1) when camber > 0, e.g. 0.5 for mid-chord");
  }
  g.profile.chord = t.positive("chord", "chord length, m");
  g.profile.leading_edge = t.vec2("leading_edge", "leading edge [x, y], m");
  const double alpha =
      t.number_or("angle_of_attack_deg", 0.0,
                  "angle of attack in degrees, positive nose up for a flow in +x, about the LE");
  if (!(std::abs(alpha) < 90.0)) t.fail("angle_of_attack_deg", "must lie within (-90, 90)");
  g.profile.angle_of_attack = alpha * M_PI / 180.0;
  g.element_size = t.positive("element_size", "vertex spacing along the surface, m");
  if (g.element_size > 0.1 * g.profile.chord) {
    t.fail("element_size",
           fmt::format("must not exceed chord / 10 = {:.6g} m", 0.1 * g.profile.chord));
  }
  g.spacing =
      t.choice("spacing", "uniform", {"uniform", "cosine"},
               "vertex spacing: equal arc length, or cosine-clustered at both edges") == "cosine"
          ? geometry::NacaSpacing::cosine
          : geometry::NacaSpacing::uniform;
  return g;
}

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
    // The naca mesh is a hollow band: its inner face is a boundary too, and must not become
    // a wall the fluid could see.
    if (body.wetted && b.string("mesh", "") == "naca" && body.wetted_group != "wetted" &&
        body.wetted_group != "upper" && body.wetted_group != "lower") {
      b.fail("wetted_group",
             "a \"naca\" mesh is a hollow band of elements; set wetted_group = \"wetted\" so "
             "only its outer surface meets the fluid");
    }
    spec.bodies.push_back(std::move(body));
  }
  return spec;
}

}  // namespace ghostfsi::fem
