// The [structure] section of a case file and its [[structure.body]] tables, SI units:
//
//   [structure]
//   damping = 0.0              # mass-proportional damping c (1/s), default 0
//   safety = 0.8               # fraction of the critical time step, default 0.8
//   gravity = [0.0, -2.0]      # body force per unit mass on deformable bodies (m/s^2), default 0
//   drop_buried_segments = true  # drop wetted segments inside another body, default true
//   [[structure.body]]
//   name = "bar"
//   kind = "deformable"        # or "rigid"
//   mesh = "turek_hron_bar"    # rectangle | turek_hron_bar | ring | channel_wall | naca | gmsh
//     rectangle:      origin = [x, y], lx, ly, nx, ny, angle (rad, default 0)
//     turek_hron_bar: nx, ny
//     ring:           center = [x, y], r_in, r_out, n_theta, n_r
//     channel_wall:   p0 = [x, y], p1 = [x, y], thickness, n_along, n_across (wall on the
//                     right of p0 -> p1); or, instead of n_along, segment_min, segment_max (m)
//                     and seed: elements of pseudo-random lengths (fem::random_cuts)
//     naca:           code = "5515" (or camber, camber_position, thickness_ratio as fractions
//                     of the chord), chord, leading_edge = [x, y], angle_of_attack_deg (0,
//                     nose up for a flow in +x, about the leading edge), element_size (m,
//                     along the surface), spacing = "uniform" | "cosine", layers (1),
//                     layer_thickness (m, default layers x element_size); needs
//                     wetted_group = "wetted" when wetted (the band is hollow)
//     gmsh:           file (relative to the case file), format 2.2 or 4.1 ASCII
//   material = "saint_venant_kirchhoff"   # | neo_hookean | linear_elastic (deformable)
//   rho = 1000.0; E = 1.4e6; nu = 0.4
//   clamp = { circle = { center = [0.2, 0.2], radius = 0.0500001 },
//             box = { min = [x, y], max = [x, y] }, group = "name" }   # any of them, united
//   motion = { kind = "fixed" }  # | constant_velocity: velocity, omega, pivot
//                                # | sliding: velocity (the wall stays, its surface moves)
//                                # | sinusoidal: amplitude, angle_amplitude, frequency, phase,
//                                pivot
//   wetted = true               # boundary edges become coupling segments
//   wetted_group = "wet"        # optional: only the edges of this edge group
#pragma once

#include "case/reader.hpp"
#include "fem/structure_spec.hpp"
#include "geometry/naca.hpp"

namespace ghostfsi::fem {

// Throws CaseError naming the file, line and key.
[[nodiscard]] StructureSpec parse_structure(const Table& structure);

// The profile keys of a "naca" body mesh, also read by the fluid-region shape "naca" so a body
// and the region it excludes are built from the same keys: code or camber/camber_position/
// thickness_ratio, chord, leading_edge, angle_of_attack_deg, element_size, spacing.
[[nodiscard]] geometry::NacaGeometry parse_naca_geometry(const Table& table);

}  // namespace ghostfsi::fem
