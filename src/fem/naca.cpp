#include "fem/naca.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ghostfsi::fem {
namespace {

using geometry::Point;

double cross(Point a, Point b) {
  return a[0] * b[1] - a[1] * b[0];
}
Point sub(Point a, Point b) {
  return {a[0] - b[0], a[1] - b[1]};
}

// Distance from o along the unit direction d to the first polygon edge not touching vertex i.
double ray_to_polygon(const std::vector<Point>& p, std::size_t i, Point d) {
  const std::size_t n = p.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < n; ++a) {
    const std::size_t b = (a + 1) % n;
    if (a == i || b == i) continue;
    const Point e = sub(p[b], p[a]);
    const double den = cross(d, e);
    if (std::abs(den) < 1e-300) continue;
    const Point w = sub(p[a], p[i]);
    const double t = cross(w, e) / den;  // along the ray
    const double u = cross(w, d) / den;  // along the edge
    if (t > 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
  }
  return best;
}

// Radius of the circle through three points; infinite when they are collinear.
double circumradius(Point a, Point b, Point c) {
  const double ab = std::hypot(b[0] - a[0], b[1] - a[1]);
  const double bc = std::hypot(c[0] - b[0], c[1] - b[1]);
  const double ca = std::hypot(a[0] - c[0], a[1] - c[1]);
  const double area2 = std::abs(cross(sub(b, a), sub(c, a)));
  if (area2 <= 0.0) return std::numeric_limits<double>::infinity();
  return ab * bc * ca / (2.0 * area2);
}

bool segments_cross(Point a, Point b, Point c, Point d) {
  const double d1 = cross(sub(b, a), sub(c, a)), d2 = cross(sub(b, a), sub(d, a));
  const double d3 = cross(sub(d, c), sub(a, c)), d4 = cross(sub(d, c), sub(b, c));
  return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}

}  // namespace

Mesh naca_mesh(const geometry::NacaGeometry& g, const NacaMeshOptions& opt) {
  if (opt.layers < 1 || opt.layers > 50) {
    throw std::invalid_argument("naca_mesh: layers must be from 1 to 50");
  }
  if (!(opt.layer_thickness > 0.0 && opt.layer_thickness < 0.25 * g.profile.t * g.profile.chord)) {
    throw std::invalid_argument(
        "naca_mesh: layer thickness must be positive and below a quarter of the profile's "
        "thickness t * chord");
  }
  const geometry::NacaOutline outline = geometry::naca_outline(g);
  const std::vector<Point>& p = outline.points;
  const std::size_t n = p.size();
  const int K = opt.layers;

  // Depth of the band at each vertex, along the vertex normal (the mean of its two edges'):
  //  - at most a quarter of the way through the profile, so the upper and lower bands never
  //    meet where the section thins out towards the trailing edge;
  //  - at most half the local radius of curvature, so the band's inner face stays smooth
  //    around the nose; at the sharp trailing edge that radius is about half the last edge,
  //    which puts the inner trailing-edge node between the last stations of both surfaces.
  std::vector<Point> normal(n);
  std::vector<double> depth(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = p[(i + n - 1) % n], b = p[i], c = p[(i + 1) % n];
    const Point e1 = sub(b, a), e2 = sub(c, b);
    const double l1 = std::hypot(e1[0], e1[1]), l2 = std::hypot(e2[0], e2[1]);
    Point nu{e1[1] / l1 + e2[1] / l2, -e1[0] / l1 - e2[0] / l2};  // outward
    const double ln = std::hypot(nu[0], nu[1]);
    nu = {nu[0] / ln, nu[1] / ln};
    normal[i] = nu;
    const double across = ray_to_polygon(p, i, {-nu[0], -nu[1]});
    const bool convex = cross(e1, e2) > 0.0;
    const double radius = convex ? circumradius(a, b, c) : std::numeric_limits<double>::infinity();
    depth[i] = std::min({opt.layer_thickness, 0.25 * across, 0.5 * radius});
  }

  Mesh m;
  auto id = [n](std::size_t i, int k) { return static_cast<int>(k * n + i); };
  for (int k = 0; k <= K; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const double d = depth[i] * k / K;
      m.x.push_back(p[i][0] - d * normal[i][0]);
      m.y.push_back(p[i][1] - d * normal[i][1]);
    }
  }
  auto node = [&m](int v) -> Point { return {m.x[v], m.y[v]}; };
  for (int k = 0; k < K; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1) % n;
      // Outer edge i -> j has the body on its left; the next ring lies on that side.
      const std::array<int, 4> q{id(i, k), id(j, k), id(j, k + 1), id(i, k + 1)};
      // Strict convexity at all four corners: the bilinear map's Jacobian is then positive
      // everywhere in the element, not only at the Gauss points.
      for (int c = 0; c < 4; ++c) {
        const Point a = node(q[c]), b = node(q[(c + 1) % 4]), d = node(q[(c + 2) % 4]);
        const Point u = sub(b, a), v = sub(d, b);
        if (!(cross(u, v) > 1e-12 * std::hypot(u[0], u[1]) * std::hypot(v[0], v[1]))) {
          throw std::invalid_argument(
              "naca_mesh: the element at x/c = " + std::to_string(outline.station[i]) + " (layer " +
              std::to_string(k + 1) + ") is not convex; lower layer_thickness or element_size");
        }
      }
      m.quads.push_back(q);
    }
  }
  // The hollow's face must be a simple polygon, or bands from opposite surfaces overlap.
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 2; b < n; ++b) {
      if (a == 0 && b == n - 1) continue;  // neighbours through the closing edge
      if (segments_cross(node(id(a, K)), node(id(a + 1, K)), node(id(b, K)),
                         node(id((b + 1) % n, K)))) {
        throw std::invalid_argument(
            "naca_mesh: the inner face of the layers crosses itself; "
            "lower layer_thickness");
      }
    }
  }

  auto& wet = m.edge_groups["wetted"];
  auto& upper = m.edge_groups["upper"];
  auto& lower = m.edge_groups["lower"];
  auto& inner = m.edge_groups["inner"];
  auto& wet_nodes = m.node_groups["wetted"];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Edge e{id(i, 0), id(j, 0)};
    wet.push_back(e);
    (static_cast<int>(i) < outline.n_upper ? upper : lower).push_back(e);
    inner.push_back({id(j, K), id(i, K)});  // the hollow is on its right
    wet_nodes.push_back(id(i, 0));
  }
  m.node_groups["trailing_edge"] = {id(0, 0)};
  m.node_groups["leading_edge"] = {id(static_cast<std::size_t>(outline.n_upper), 0)};
  auto& all = m.edge_groups["boundary"];
  all = wet;
  all.insert(all.end(), inner.begin(), inner.end());
  return m;
}

}  // namespace ghostfsi::fem
