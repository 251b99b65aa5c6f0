#include "fem/meshers.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace ghostfsi::fem {
namespace {

void require_positive(int n, const char* what) {
  if (n < 1) throw std::invalid_argument(std::string("mesher: ") + what + " must be >= 1");
}

// Quads between the along-coordinates u[0..nx] and v = ly j / ny, rotated by `angle` about
// (u, v) = (0, 0), which is placed at `origin`.
Mesh strip_mesh(std::array<double, 2> origin, const std::vector<double>& u, double ly, int ny,
                double angle) {
  const int nx = static_cast<int>(u.size()) - 1;
  Mesh m;
  const double c = std::cos(angle), s = std::sin(angle);
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double v = ly * j / ny;
      m.x.push_back(origin[0] + c * u[i] - s * v);
      m.y.push_back(origin[1] + s * u[i] + c * v);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }

  auto& left = m.node_groups["left"];
  auto& right = m.node_groups["right"];
  for (int j = 0; j <= ny; ++j) {
    left.push_back(id(0, j));
    right.push_back(id(nx, j));
  }
  auto& bottom = m.node_groups["bottom"];
  auto& top = m.node_groups["top"];
  for (int i = 0; i <= nx; ++i) {
    bottom.push_back(id(i, 0));
    top.push_back(id(i, ny));
  }
  // Walk the boundary counter-clockwise so every edge has the body on its left.
  auto& eb = m.edge_groups["bottom"];
  auto& er = m.edge_groups["right"];
  auto& et = m.edge_groups["top"];
  auto& el = m.edge_groups["left"];
  for (int i = 0; i < nx; ++i) eb.push_back({id(i, 0), id(i + 1, 0)});
  for (int j = 0; j < ny; ++j) er.push_back({id(nx, j), id(nx, j + 1)});
  for (int i = nx; i > 0; --i) et.push_back({id(i, ny), id(i - 1, ny)});
  for (int j = ny; j > 0; --j) el.push_back({id(0, j), id(0, j - 1)});
  auto& all = m.edge_groups["boundary"];
  for (const auto* g : {&eb, &er, &et, &el}) all.insert(all.end(), g->begin(), g->end());
  return m;
}

}  // namespace

Mesh rectangle_mesh(std::array<double, 2> origin, double lx, double ly, int nx, int ny,
                    double angle) {
  require_positive(nx, "nx");
  require_positive(ny, "ny");
  if (!(lx > 0.0 && ly > 0.0)) throw std::invalid_argument("rectangle_mesh: sides must be > 0");
  std::vector<double> u(static_cast<std::size_t>(nx) + 1);
  for (int i = 0; i <= nx; ++i) u[i] = lx * i / nx;
  return strip_mesh(origin, u, ly, ny, angle);
}

Mesh turek_hron_bar_mesh(int nx, int ny) {
  Mesh m = rectangle_mesh({kTurekHronBarX0, 0.19}, 0.6 - kTurekHronBarX0, 0.02, nx, ny);
  m.node_groups["clamped"] = m.node_groups["left"];
  auto& wet = m.edge_groups["wetted"];
  for (const char* side : {"bottom", "right", "top"}) {
    const auto& g = m.edge_groups[side];
    wet.insert(wet.end(), g.begin(), g.end());
  }
  return m;
}

Mesh ring_mesh(std::array<double, 2> center, double r_in, double r_out, int n_theta, int n_r) {
  require_positive(n_r, "n_r");
  if (n_theta < 3) throw std::invalid_argument("ring_mesh: n_theta must be >= 3");
  if (!(r_in > 0.0 && r_out > r_in))
    throw std::invalid_argument("ring_mesh: need 0 < r_in < r_out");
  Mesh m;
  auto id = [n_theta](int i, int j) { return j * n_theta + (i % n_theta); };
  for (int j = 0; j <= n_r; ++j) {
    const double r = r_in + (r_out - r_in) * j / n_r;
    for (int i = 0; i < n_theta; ++i) {
      const double th = 2.0 * M_PI * i / n_theta;
      m.x.push_back(center[0] + r * std::cos(th));
      m.y.push_back(center[1] + r * std::sin(th));
    }
  }
  // (theta_i, r_j) -> (theta_i, r_j+1) -> (theta_i+1, r_j+1) -> (theta_i+1, r_j) is CCW.
  for (int j = 0; j < n_r; ++j) {
    for (int i = 0; i < n_theta; ++i) {
      m.quads.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
    }
  }

  auto& inner = m.node_groups["inner"];
  auto& outer = m.node_groups["outer"];
  auto& ei = m.edge_groups["inner"];
  auto& eo = m.edge_groups["outer"];
  for (int i = 0; i < n_theta; ++i) {
    inner.push_back(id(i, 0));
    outer.push_back(id(i, n_r));
    eo.push_back({id(i, n_r), id(i + 1, n_r)});  // anticlockwise around the centre
  }
  for (int i = n_theta; i > 0; --i) ei.push_back({id(i, 0), id(i - 1, 0)});  // clockwise
  auto& all = m.edge_groups["boundary"];
  all = eo;
  all.insert(all.end(), ei.begin(), ei.end());
  return m;
}

Mesh channel_wall_mesh(std::array<double, 2> p0, std::array<double, 2> p1, double thickness,
                       int n_along, int n_across) {
  require_positive(n_along, "n_along");
  const double len = std::hypot(p1[0] - p0[0], p1[1] - p0[1]);
  std::vector<double> cuts(static_cast<std::size_t>(n_along) + 1);
  for (int i = 0; i <= n_along; ++i) cuts[i] = len * i / n_along;
  return channel_wall_mesh(p0, p1, thickness, cuts, n_across);
}

Mesh channel_wall_mesh(std::array<double, 2> p0, std::array<double, 2> p1, double thickness,
                       const std::vector<double>& cuts, int n_across) {
  require_positive(n_across, "n_across");
  const double dx = p1[0] - p0[0], dy = p1[1] - p0[1];
  const double len = std::hypot(dx, dy);
  if (!(len > 0.0)) throw std::invalid_argument("channel_wall_mesh: p0 and p1 coincide");
  if (!(thickness > 0.0)) throw std::invalid_argument("channel_wall_mesh: thickness must be > 0");
  if (cuts.size() < 2 || cuts.front() != 0.0 || std::abs(cuts.back() - len) > 1e-12 * len)
    throw std::invalid_argument("channel_wall_mesh: the cuts must run from 0 to |p1 - p0|");
  for (std::size_t k = 1; k < cuts.size(); ++k) {
    if (!(cuts[k] > cuts[k - 1]))
      throw std::invalid_argument("channel_wall_mesh: the cuts must increase strictly");
  }
  // The rectangle's top side is p0->p1, so its body lies to the right of that direction.
  const double nx = -dy / len, ny = dx / len;  // left normal
  const std::array<double, 2> origin{p0[0] - thickness * nx, p0[1] - thickness * ny};
  Mesh m = strip_mesh(origin, cuts, thickness, n_across, std::atan2(dy, dx));
  m.edge_groups["wetted"] = m.edge_groups["top"];
  m.node_groups["wetted"] = m.node_groups["top"];
  return m;
}

std::vector<double> random_cuts(double length, double lmin, double lmax, std::uint64_t seed) {
  if (!(lmin > 0.0)) throw std::invalid_argument("random_cuts: segment_min must be > 0");
  if (!(lmax >= 2.0 * lmin)) {
    throw std::invalid_argument(
        "random_cuts: segment_max must be at least 2 segment_min, or a rest just longer than "
        "segment_max could not be cut into pieces within the bounds");
  }
  if (!(length >= lmin))
    throw std::invalid_argument("random_cuts: the wall is shorter than segment_min");
  std::mt19937_64 gen(seed);
  std::vector<double> cuts{0.0};
  double pos = 0.0;
  while (length - pos > lmax) {
    const double hi = std::min(lmax, length - pos - lmin);
    const double r = static_cast<double>(gen() >> 11) * 0x1.0p-53;  // [0, 1)
    pos += lmin + (hi - lmin) * r;
    cuts.push_back(pos);
  }
  cuts.push_back(length);
  return cuts;
}

}  // namespace ghostfsi::fem
