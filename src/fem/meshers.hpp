// Built-in structured meshers. Every mesh comes out counter-clockwise with node groups and
// outward-oriented edge groups named after the sides, plus the edge group "boundary".
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "fem/mesh.hpp"

namespace ghostfsi::fem {

// Rectangle [0,lx]x[0,ly] of nx x ny quads, rotated by `angle` (rad) about its lower-left
// corner, then moved so that corner sits at `origin`. Groups: left, right, bottom, top
// (in the rectangle's own frame), boundary.
[[nodiscard]] Mesh rectangle_mesh(std::array<double, 2> origin, double lx, double ly, int nx,
                                  int ny, double angle = 0.0);

// The Turek-Hron bar: 0.35 x 0.02 behind the cylinder of centre (0.2,0.2), radius 0.05; its
// left end x = 0.2 + sqrt(0.05^2 - 0.01^2) touches the cylinder. Extra groups: "clamped"
// (the left-end nodes) and "wetted" (every boundary edge except the clamped end).
[[nodiscard]] Mesh turek_hron_bar_mesh(int nx, int ny);
inline constexpr double kTurekHronBarX0 = 0.24898979485566356;  // 0.2 + sqrt(0.05^2-0.01^2)

// Annulus r_in <= r <= r_out about `center`: n_theta quads around, n_r through the wall.
// Groups: inner, outer (edges oriented so the outward normal leaves the annulus), boundary.
[[nodiscard]] Mesh ring_mesh(std::array<double, 2> center, double r_in, double r_out, int n_theta,
                             int n_r);

// A wall of thickness t along the segment p0 -> p1, lying on its right-hand side, so the fluid
// is on the left. n_along x n_across quads. Group "wetted" is the face on the line p0-p1.
[[nodiscard]] Mesh channel_wall_mesh(std::array<double, 2> p0, std::array<double, 2> p1,
                                     double thickness, int n_along, int n_across);

// The same wall cut along p0 -> p1 at the distances `cuts` from p0 (strictly increasing, from
// 0 to |p1 - p0|): element k spans cuts[k]..cuts[k+1]. Same groups.
[[nodiscard]] Mesh channel_wall_mesh(std::array<double, 2> p0, std::array<double, 2> p1,
                                     double thickness, const std::vector<double>& cuts,
                                     int n_across);

// Cut points 0 = c0 < c1 < ... < cn = length whose pieces all lie in [lmin, lmax] and are
// pseudo-random: the same seed gives the same cuts on every platform (std::mt19937_64, whose
// output the standard fixes, mapped to [0, 1) by its top 53 bits, not by a library
// distribution). Each piece is uniform in [lmin, min(lmax, rest - lmin)] while the rest is
// longer than lmax, so the rest never drops below lmin; the rest, once <= lmax, is the last
// piece. Needs lmax >= 2 lmin (else a rest just above lmax could not be split) and
// length >= lmin. The last piece and those drawn within lmin + lmax of the end are therefore
// not uniform on [lmin, lmax].
[[nodiscard]] std::vector<double> random_cuts(double length, double lmin, double lmax,
                                              std::uint64_t seed);

}  // namespace ghostfsi::fem
