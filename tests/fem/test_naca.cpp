// NACA 4-digit airfoils: eqs. (32)-(34) at hand-computed points, the placement convention
// against the OpenFOAM reference outline, the body mesh (valid elements, outward wetted
// normals, element size), the fluid-exclusion shape, and the case-file keys and errors.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "../test_support.hpp"
#include "case/case.hpp"
#include "case/case_error.hpp"
#include "case/reader.hpp"
#include "fem/naca.hpp"
#include "fem/segments.hpp"
#include "fem/structure.hpp"
#include "fem/structure_case.hpp"
#include "geometry/naca.hpp"

namespace ghostfsi::fem {
namespace {

using geometry::NacaGeometry;
using geometry::NacaProfile;
using geometry::Point;

const std::string kSource = GHOSTFSI_SOURCE_DIR;
constexpr double kDeg = M_PI / 180.0;

// The validation case of section 7.2 as the reference README states it.
NacaGeometry reference_case(double element_size) {
  NacaGeometry g;
  g.profile = geometry::naca_from_code("5515");
  g.profile.chord = 2.0;
  g.profile.leading_edge = {4.0, 3.0};
  g.profile.angle_of_attack = 15.0 * kDeg;
  g.element_size = element_size;
  return g;
}

double polygon_area(const std::vector<Point>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point& p = v[i];
    const Point& q = v[(i + 1) % v.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

// Distance from q to the closed polygon v.
double distance_to_polygon(const std::vector<Point>& v, Point q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point a = v[i], b = v[(i + 1) % v.size()];
    const double ex = b[0] - a[0], ey = b[1] - a[1];
    const double u =
        std::clamp(((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    best = std::min(best, std::hypot(a[0] + u * ex - q[0], a[1] + u * ey - q[1]));
  }
  return best;
}

TEST(NacaProfile, CodeDigits) {
  const NacaProfile p = geometry::naca_from_code("5515");
  EXPECT_DOUBLE_EQ(p.m, 0.05);
  EXPECT_DOUBLE_EQ(p.p, 0.5);
  EXPECT_DOUBLE_EQ(p.t, 0.15);
  const NacaProfile s = geometry::naca_from_code("0012");
  EXPECT_EQ(s.m, 0.0);
  EXPECT_DOUBLE_EQ(s.t, 0.12);
  EXPECT_THROW((void)geometry::naca_from_code("551"), std::invalid_argument);
  EXPECT_THROW((void)geometry::naca_from_code("55a5"), std::invalid_argument);
}

TEST(NacaProfile, CamberLineOfEq32AtHandComputedPoints) {
  // m = 0.05, p = 0.5: y_c = 0.2 (x - x^2) ahead of p, 0.2 (x - x^2) behind it as well (the
  // two branches coincide for p = 1/2), so y_c(0.25) = y_c(0.75) = 0.0375, y_c(0.5) = 0.05.
  EXPECT_NEAR(geometry::naca_camber(0.05, 0.5, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(geometry::naca_camber(0.05, 0.5, 0.25), 0.0375, 1e-15);
  EXPECT_NEAR(geometry::naca_camber(0.05, 0.5, 0.5), 0.05, 1e-15);
  EXPECT_NEAR(geometry::naca_camber(0.05, 0.5, 0.75), 0.0375, 1e-15);
  EXPECT_NEAR(geometry::naca_camber(0.05, 0.5, 1.0), 0.0, 1e-15);
  // p = 0.4 (NACA 2412): behind p, y_c = 0.02 (0.2 + 0.8 x - x^2) / 0.36.
  EXPECT_NEAR(geometry::naca_camber(0.02, 0.4, 0.7), 0.02 * (0.2 + 0.56 - 0.49) / 0.36, 1e-15);
  EXPECT_NEAR(geometry::naca_camber(0.02, 0.4, 0.2), 0.02 * (0.16 - 0.04) / 0.16, 1e-15);
  // The slope is the derivative (central differences), zero at p, continuous there.
  for (double x : {0.05, 0.2, 0.39, 0.41, 0.7, 0.95}) {
    const double h = 1e-6;
    const double fd =
        (geometry::naca_camber(0.02, 0.4, x + h) - geometry::naca_camber(0.02, 0.4, x - h)) /
        (2 * h);
    EXPECT_NEAR(geometry::naca_camber_slope(0.02, 0.4, x), fd, 1e-8) << x;
  }
  EXPECT_NEAR(geometry::naca_camber_slope(0.02, 0.4, 0.4), 0.0, 1e-15);
  EXPECT_NEAR(geometry::naca_camber_slope(0.05, 0.5, 0.0), 0.2, 1e-15);
  EXPECT_EQ(geometry::naca_camber(0.0, 0.0, 0.3), 0.0);  // symmetric: p unused
}

TEST(NacaProfile, ThicknessOfEq33ClosedTrailingEdge) {
  // 5 t (0.2969 sqrt(x) - 0.1260 x - 0.3516 x^2 + 0.2843 x^3 - 0.1036 x^4), t = 0.15, by hand.
  EXPECT_NEAR(geometry::naca_thickness(0.15, 0.5), 0.0660768775, 1e-9);
  EXPECT_NEAR(geometry::naca_thickness(0.15, 0.1), 0.0585344728, 1e-9);
  EXPECT_EQ(geometry::naca_thickness(0.15, 0.0), 0.0);
  EXPECT_NEAR(geometry::naca_thickness(0.15, 1.0), 0.0, 1e-15);  // closed trailing edge
  // Maximum thickness 2 y_t = 0.15 c at x = 0.3 c.
  double best = 0.0, at = 0.0;
  for (int k = 0; k <= 10000; ++k) {
    const double x = k / 10000.0, y = 2.0 * geometry::naca_thickness(0.15, x);
    if (y > best) best = y, at = x;
  }
  EXPECT_NEAR(best, 0.15, 2e-4);
  EXPECT_NEAR(at, 0.30, 0.01);
}

TEST(NacaProfile, SurfacePointsOfEq34LieAtYtNormalToTheCamberLine) {
  NacaProfile p = geometry::naca_from_code("5515");
  for (double x : {0.02, 0.25, 0.5, 0.8}) {
    const Point u = geometry::naca_surface_local(p, x, true);
    const Point l = geometry::naca_surface_local(p, x, false);
    const double yc = geometry::naca_camber(p.m, p.p, x), yt = geometry::naca_thickness(p.t, x);
    // Upper and lower are symmetric about the camber point, y_t away, along its normal.
    EXPECT_NEAR(0.5 * (u[0] + l[0]), x, 1e-15);
    EXPECT_NEAR(0.5 * (u[1] + l[1]), yc, 1e-15);
    EXPECT_NEAR(std::hypot(u[0] - x, u[1] - yc), yt, 1e-14);
    const double slope = geometry::naca_camber_slope(p.m, p.p, x);
    EXPECT_NEAR((u[0] - x) * 1.0 + (u[1] - yc) * slope, 0.0, 1e-14);  // normal to (1, y_c')
    EXPECT_GT(u[1], l[1]);
  }
  // x = 0.25 by hand: phi = atan(0.1), y_t = 0.75 (0.14845 - 0.0315 - 0.021975 + 0.00444219 -
  // 0.000404688) = 0.0742503.
  const double yt = 0.75 * (0.14845 - 0.0315 - 0.021975 + 0.0044421875 - 0.0004046875);
  const Point u = geometry::naca_surface_local(p, 0.25, true);
  EXPECT_NEAR(u[0], 0.25 - yt * 0.1 / std::sqrt(1.01), 1e-12);
  EXPECT_NEAR(u[1], 0.0375 + yt / std::sqrt(1.01), 1e-12);
}

TEST(NacaProfile, RotatedNoseUpAboutTheLeadingEdge) {
  const auto o = geometry::naca_outline(reference_case(0.01));
  const Point te = o.points[0], le = o.points[o.n_upper];
  EXPECT_NEAR(le[0], 4.0, 1e-12);
  EXPECT_NEAR(le[1], 3.0, 1e-12);
  // The README: trailing edge at (5.932, 2.482), i.e. LE + c (cos 15, -sin 15).
  EXPECT_NEAR(te[0], 4.0 + 2.0 * std::cos(15 * kDeg), 1e-12);
  EXPECT_NEAR(te[1], 3.0 - 2.0 * std::sin(15 * kDeg), 1e-12);
  EXPECT_NEAR(te[0], 5.932, 5e-4);
  EXPECT_NEAR(te[1], 2.482, 5e-4);
  // The upper surface is above the lower one: at mid-chord its point is higher.
  const Point up = geometry::naca_surface_point(reference_case(0.01).profile, 0.5, true);
  const Point lo = geometry::naca_surface_point(reference_case(0.01).profile, 0.5, false);
  EXPECT_GT(up[1], lo[1]);
  EXPECT_GT(polygon_area(o.points), 0.0);  // counter-clockwise
}

TEST(NacaProfile, MatchesTheOpenFoamReferenceOutline) {
  // The reference mesh's own points (global coordinates, cosine-spaced): every one lies on
  // our polygon to within the chord sag of a 2.5 mm element, so m, p, t, (32)-(34), the
  // closed-edge coefficients, the rotation sense and the pivot all agree.
  std::ifstream in(kSource + "/tests/fem/data/naca5515_a15_openfoam_outline.dat");
  ASSERT_TRUE(in.good());
  const auto o = geometry::naca_outline(reference_case(0.0025));
  std::string line;
  int count = 0;
  double worst = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    Point q;
    s >> q[0] >> q[1];
    worst = std::max(worst, distance_to_polygon(o.points, q));
    ++count;
  }
  EXPECT_GT(count, 1000);
  EXPECT_LT(worst, 5e-5);
}

// A = integral of 2 y_t ds along the camber line: the offsets +-y_t along its normal sweep the
// profile, and the curvature terms of the two sides cancel. With x = (1 - cos b)/2 the
// integrand is smooth for the trapezoidal rule.
double profile_area(const NacaProfile& p) {
  const int n = 200000;
  double a = 0.0;
  for (int k = 1; k < n; ++k) {
    const double b = M_PI * k / n, x = 0.5 * (1 - std::cos(b)), dxdb = 0.5 * std::sin(b);
    const double slope = geometry::naca_camber_slope(p.m, p.p, x);
    a += 2.0 * geometry::naca_thickness(p.t, x) * std::sqrt(1 + slope * slope) * dxdb;
  }
  return a * (M_PI / n) * p.chord * p.chord;
}

TEST(NacaProfile, PolygonAreaMatchesTheThicknessIntegral) {
  // Symmetric: 10 t (0.2969 * 2/3 - 0.126/2 - 0.3516/3 + 0.2843/4 - 0.1036/5) c^2.
  NacaGeometry sym;
  sym.profile = geometry::naca_from_code("0015");
  sym.profile.chord = 2.0;
  sym.element_size = 0.002;
  const double exact = 1.5 * (0.2969 * 2 / 3 - 0.063 - 0.1172 + 0.071075 - 0.02072) * 4.0;
  EXPECT_NEAR(profile_area(sym.profile), exact, 1e-6 * exact);
  EXPECT_NEAR(polygon_area(geometry::naca_outline(sym).points), exact, 2e-4 * exact);
  const NacaGeometry g = reference_case(0.002);
  const double a = profile_area(g.profile);
  EXPECT_NEAR(polygon_area(geometry::naca_outline(g).points), a, 2e-4 * a);
  // Cosine spacing puts long edges mid-chord, but the area still converges.
  NacaGeometry c = g;
  c.spacing = geometry::NacaSpacing::cosine;
  EXPECT_NEAR(polygon_area(geometry::naca_outline(c).points), a, 1e-3 * a);
}

TEST(NacaProfile, UniformSpacingGivesTheElementSize) {
  for (double h : {0.04, 0.01, 0.003}) {
    const auto o = geometry::naca_outline(reference_case(h));
    const std::size_t n = o.points.size();
    double lmin = 1e9, lmax = 0.0, total = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const Point a = o.points[i], b = o.points[(i + 1) % n];
      const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
      lmin = std::min(lmin, l);
      lmax = std::max(lmax, l);
      total += l;
    }
    // Arc length is equal per surface; chords of the arcs differ only where curvature does.
    EXPECT_NEAR(total / n, h, 0.01 * h) << h;
    EXPECT_GT(lmin, 0.95 * h) << h;  // the nose: chord 2.6 % short of the arc at 4 cm
    EXPECT_LT(lmax, 1.03 * h) << h;
  }
}

// J = d(x, y)/d(xi, eta) of the bilinear map at (xi, eta).
double jacobian(const Mesh& m, int q, double xi, double eta) {
  const auto& n = m.quads[q];
  const double dxi[4] = {-(1 - eta), (1 - eta), (1 + eta), -(1 + eta)};
  const double deta[4] = {-(1 - xi), -(1 + xi), (1 + xi), (1 - xi)};
  double a = 0, b = 0, c = 0, d = 0;
  for (int k = 0; k < 4; ++k) {
    a += 0.25 * dxi[k] * m.x[n[k]];
    b += 0.25 * deta[k] * m.x[n[k]];
    c += 0.25 * dxi[k] * m.y[n[k]];
    d += 0.25 * deta[k] * m.y[n[k]];
  }
  return a * d - b * c;
}

struct MeshCase {
  const char* code;
  double chord, alpha_deg, h;
  int layers;
  double thickness;
  geometry::NacaSpacing spacing;
};

TEST(NacaMesh, EveryElementValidAndWettedNormalsPointIntoTheFluid) {
  const MeshCase cases[] = {
      {"5515", 2.0, 15.0, 0.01, 1, 0.01, geometry::NacaSpacing::uniform},
      {"5515", 2.0, 15.0, 0.005, 3, 0.02, geometry::NacaSpacing::uniform},
      {"5515", 2.0, 15.0, 0.02, 2, 0.05, geometry::NacaSpacing::cosine},
      {"0012", 1.0, -5.0, 0.004, 1, 0.004, geometry::NacaSpacing::uniform},
      {"9430", 0.5, 30.0, 0.002, 4, 0.02, geometry::NacaSpacing::cosine},
      {"2406", 1.0, 0.0, 0.01, 2, 0.01, geometry::NacaSpacing::uniform},
  };
  const double g = 1.0 / std::sqrt(3.0);
  for (const auto& mc : cases) {
    SCOPED_TRACE(std::string(mc.code) + " h=" + std::to_string(mc.h));
    NacaGeometry geo;
    geo.profile = geometry::naca_from_code(mc.code);
    geo.profile.chord = mc.chord;
    geo.profile.leading_edge = {1.0, -2.0};
    geo.profile.angle_of_attack = mc.alpha_deg * kDeg;
    geo.element_size = mc.h;
    geo.spacing = mc.spacing;
    const Mesh m = naca_mesh(geo, {mc.layers, mc.thickness});
    EXPECT_NO_THROW(validate(m));
    const auto outline = geometry::naca_outline(geo);
    const int n = static_cast<int>(outline.points.size());
    EXPECT_EQ(m.num_quads(), n * mc.layers);
    EXPECT_EQ(m.num_nodes(), n * (mc.layers + 1));
    double area = 0.0;
    for (int q = 0; q < m.num_quads(); ++q) {
      for (double xi : {-g, g}) {
        for (double eta : {-g, g}) ASSERT_GT(jacobian(m, q, xi, eta), 0.0) << "quad " << q;
      }
      area += 0.5 * quad_signed_area2(m, q);
    }
    // The band fills the outline minus the hollow.
    std::vector<Point> hollow;
    for (int i = 0; i < n; ++i) hollow.push_back({m.x[mc.layers * n + i], m.y[mc.layers * n + i]});
    EXPECT_NEAR(area, polygon_area(outline.points) - polygon_area(hollow), 1e-12);
    EXPECT_GT(polygon_area(hollow), 0.0);
    // The band is no deeper than asked.
    for (int i = 0; i < n; ++i) {
      EXPECT_LE(std::hypot(hollow[i][0] - m.x[i], hollow[i][1] - m.y[i]),
                mc.thickness * (1 + 1e-12));
    }

    const auto segs = wetted_segments(m, "wetted", 0, 0);
    ASSERT_EQ(static_cast<int>(segs.size()), n);
    const geometry::Shape solid = geometry::naca_shape(geo);
    double total = 0.0;
    for (std::size_t s = 0; s < segs.size(); ++s) {
      // Node k of the mesh is outline point k: each segment runs k -> k + 1, as the outline.
      EXPECT_EQ(segs[s].b, (segs[s].a + 1) % n);
      const auto mid = segment_midpoint(segs[s], m.x, m.y);
      const auto nrm = segment_normal(segs[s], m.x, m.y);
      const double eps = 1e-3 * mc.h;
      EXPECT_FALSE(solid.contains(mid[0] + eps * nrm[0], mid[1] + eps * nrm[1])) << s;
      EXPECT_TRUE(solid.contains(mid[0] - eps * nrm[0], mid[1] - eps * nrm[1])) << s;
      total += segment_length(segs[s], m.x, m.y);
    }
    EXPECT_NEAR(total / n, mc.h, 0.02 * mc.h);
    // The inner face is a boundary too, but not in "wetted".
    EXPECT_EQ(static_cast<int>(wetted_segments(m, "", 0, 0).size()), 2 * n);
    EXPECT_EQ(m.node_groups.at("trailing_edge")[0], 0);
    EXPECT_EQ(m.node_groups.at("leading_edge")[0], outline.n_upper);
  }
}

TEST(NacaMesh, RejectsABandTooDeepOrBadOptions) {
  NacaGeometry g = reference_case(0.01);
  EXPECT_THROW((void)naca_mesh(g, {1, 0.2}), std::invalid_argument);  // > t c / 4 = 0.075
  EXPECT_THROW((void)naca_mesh(g, {0, 0.01}), std::invalid_argument);
  g.element_size = 0.5;  // > chord / 10
  EXPECT_THROW((void)naca_mesh(g, {1, 0.01}), std::invalid_argument);
}

TEST(NacaShape, ClearanceGrowsTheProfile) {
  const NacaGeometry g = reference_case(0.01);
  const auto o = geometry::naca_outline(g);
  const geometry::Shape bare = geometry::naca_shape(g);
  const geometry::Shape grown = geometry::naca_shape(g, 0.004);
  EXPECT_EQ(bare.vertices.size(), o.points.size());
  EXPECT_NEAR(bare.area(), polygon_area(o.points), 1e-14);
  int checked = 0;
  for (std::size_t i = 1; i < o.points.size(); i += 7) {
    const Point a = o.points[i], b = o.points[(i + 1) % o.points.size()];
    const double dx = b[0] - a[0], dy = b[1] - a[1], l = std::hypot(dx, dy);
    const Point mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])}, n{dy / l, -dx / l};
    // 3 mm out: outside the bare profile, inside the grown one; 5 mm out: outside both.
    EXPECT_FALSE(bare.contains(mid[0] + 0.003 * n[0], mid[1] + 0.003 * n[1]));
    EXPECT_TRUE(grown.contains(mid[0] + 0.003 * n[0], mid[1] + 0.003 * n[1])) << i;
    EXPECT_FALSE(grown.contains(mid[0] + 0.005 * n[0], mid[1] + 0.005 * n[1])) << i;
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // Perimeter x clearance, to first order.
  double perimeter = 0.0;
  for (std::size_t i = 0; i < o.points.size(); ++i) {
    const Point a = o.points[i], b = o.points[(i + 1) % o.points.size()];
    perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
  }
  EXPECT_NEAR(grown.area() - bare.area(), 0.004 * perimeter, 0.05 * 0.004 * perimeter);
}

// ---- case files ----------------------------------------------------------------------------

const char* const kBody = R"(
[structure]
[[structure.body]]
name = "airfoil"
kind = "rigid"
mesh = "naca"
code = "5515"
chord = 2.0
leading_edge = [4.0, 3.0]
angle_of_attack_deg = 15.0
element_size = 0.02
layers = 2
wetted = true
wetted_group = "wetted"
)";

StructureSpec parse_text(const std::string& text) {
  const auto doc = CaseDocument::from_text(text, "naca.toml");
  auto spec = parse_structure(doc.root().required_table("structure", "the structure"));
  doc.reject_unread_keys();
  return spec;
}

std::string structure_error(const std::string& text) {
  try {
    (void)parse_text(text);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

TEST(NacaCase, BodyBuildsARigidStructureWithTheOutlineAsSegments) {
  const StructureSpec spec = parse_text(kBody);
  ASSERT_EQ(spec.bodies.size(), 1u);
  const Mesh& m = spec.bodies[0].mesh;
  const auto o = geometry::naca_outline(reference_case(0.02));
  EXPECT_EQ(m.num_quads(), 2 * static_cast<int>(o.points.size()));
  Structure s(spec);
  EXPECT_EQ(s.segments().size(), o.points.size());
  // Default depth: layers x element_size = 0.04 m at mid-chord.
  const int n = static_cast<int>(o.points.size());
  const int mid = o.n_upper / 2;
  EXPECT_NEAR(std::hypot(m.x[2 * n + mid] - m.x[mid], m.y[2 * n + mid] - m.y[mid]), 0.04, 1e-12);
  // The same keys by numbers give the same mesh.
  const StructureSpec by_numbers = parse_text(ghostfsi::testing::replace_once(
      kBody, "code = \"5515\"", "camber = 0.05\ncamber_position = 0.5\nthickness_ratio = 0.15"));
  EXPECT_EQ(by_numbers.bodies[0].mesh.x, m.x);
}

TEST(NacaCase, ErrorsNameTheKeyAndTheFix) {
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "wetted_group = \"wetted\"", ""))
                .find("wetted_group"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "code = \"5515\"",
                                                            "code = \"5515\"\ncamber = 0.05"))
                .find("not both"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "\"5515\"", "\"55x5\""))
                .find("four digits"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "layers = 2",
                                                            "layers = 2\nlayer_thickness = 0.1"))
                .find("layer_thickness"),
            std::string::npos);
  EXPECT_NE(structure_error(
                ghostfsi::testing::replace_once(kBody, "element_size = 0.02", "element_size = 0.5"))
                .find("chord / 10"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "chord = 2.0", "chord = -2.0"))
                .find("chord"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "15.0", "95.0"))
                .find("angle_of_attack_deg"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "code = \"5515\"",
                                                            "camber = 0.05\nthickness_ratio = "
                                                            "0.15"))
                .find("camber_position"),
            std::string::npos);
  EXPECT_NE(structure_error(ghostfsi::testing::replace_once(kBody, "layers = 2",
                                                            "layers = 2\nspacing = \"even\""))
                .find("uniform"),
            std::string::npos);
}

TEST(NacaCase, FluidRegionExcludesTheSamePolygon) {
  const std::string text = std::string(R"(
[case]
name = "naca_box"
[domain]
x_min = 0.0
x_max = 8.0
y_min = 0.0
y_max = 6.0
[fluid]
rho0 = 1000.0
c0 = 10.0
dx = 0.05
[time]
t_end = 0.1
[[fluid.region]]
shape = "rectangle"
x_min = 0.0
x_max = 8.0
y_min = 0.0
y_max = 6.0
[[fluid.region.exclude]]
shape = "naca"
code = "5515"
chord = 2.0
leading_edge = [4.0, 3.0]
angle_of_attack_deg = 15.0
element_size = 0.02
)") + kBody;
  const Case c = load_case(CaseDocument::from_text(text, "naca_box.toml"));
  ASSERT_EQ(c.regions.size(), 1u);
  ASSERT_EQ(c.regions[0].exclude.size(), 1u);
  const auto& ex = c.regions[0].exclude[0];
  const Mesh& m = c.structure->bodies[0].mesh;
  const auto& wet = m.node_groups.at("wetted");
  ASSERT_EQ(ex.vertices.size(), wet.size());
  for (std::size_t k = 0; k < wet.size(); ++k) {
    EXPECT_EQ(ex.vertices[k][0], m.x[wet[k]]);
    EXPECT_EQ(ex.vertices[k][1], m.y[wet[k]]);
  }
  EXPECT_TRUE(ex.contains(5.0, 2.8));  // inside the profile, ahead of mid-chord
  EXPECT_FALSE(ex.contains(5.0, 3.2));
}

}  // namespace
}  // namespace ghostfsi::fem
