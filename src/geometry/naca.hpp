// NACA 4-digit airfoils, eqs. (32)-(34) of the paper: the camber line, the thickness
// distribution and the surface points, placed in the plane by chord, leading edge and angle
// of attack. Shared by the FEM body mesher (fem/naca.hpp) and the fluid-region shape that keeps
// particles out of the profile, so both see the same polygon.
//
// Thickness: the closed-trailing-edge set of coefficients (0.2843, -0.1036), as the OpenFOAM
// reference in shared/reference/naca uses; the paper's (33) prints the open-edge set (0.284,
// -0.1015), whose edge is 0.0021 t c thick and would need a blunt base in the mesh.
#pragma once

#include <string>
#include <vector>

#include "geometry/shape.hpp"

namespace ghostfsi::geometry {

// All lengths of m, p, t are fractions of the chord, e.g. NACA 5515: m = 0.05, p = 0.5,
// t = 0.15.
struct NacaProfile {
  double m = 0.0;   // maximum camber
  double p = 0.0;   // chordwise position of the maximum camber (ignored when m = 0)
  double t = 0.12;  // maximum thickness
  double chord = 1.0;
  Point leading_edge{0.0, 0.0};
  // Radians, positive nose up for a flow in +x: the profile turns clockwise about the leading
  // edge, so the trailing edge goes down (the reference README's convention).
  double angle_of_attack = 0.0;
};

enum class NacaSpacing {
  uniform,  // equal arc length between vertices on each surface
  cosine,   // x/c = (1 - cos beta) / 2 with beta uniform: clustered at both edges
};

// The polygon a body and its fluid exclusion are built from.
struct NacaGeometry {
  NacaProfile profile;
  double element_size = 0.01;  // target vertex spacing along the surface, m
  NacaSpacing spacing = NacaSpacing::uniform;
};

// "5515" -> m = 0.05, p = 0.5, t = 0.15. Throws std::invalid_argument unless four digits.
[[nodiscard]] NacaProfile naca_from_code(const std::string& code);

// Throws std::invalid_argument for a profile (32)-(34) cannot build.
void check_profile(const NacaProfile& profile);

double naca_camber(double m, double p, double x);        // y_c of (32), chord units
double naca_camber_slope(double m, double p, double x);  // dy_c/dx_c of (32)
double naca_thickness(double t, double x);               // y_t of (33), closed trailing edge

// (34): the upper or lower surface point at chord station x in [0, 1], chord units, profile
// frame (leading edge at the origin, chord along +x).
[[nodiscard]] Point naca_surface_local(const NacaProfile& profile, double x, bool upper);
// Chord units in the profile frame -> metres in the plane (scale, rotate about the LE, move).
[[nodiscard]] Point naca_place(const NacaProfile& profile, Point local);
[[nodiscard]] inline Point naca_surface_point(const NacaProfile& profile, double x, bool upper) {
  return naca_place(profile, naca_surface_local(profile, x, upper));
}

// The closed surface polygon, counter-clockwise (the profile on the left of every edge):
// points[0] is the trailing edge, points[1..n_upper-1] the upper surface towards the leading
// edge, points[n_upper] the leading edge, then the lower surface back towards the trailing
// edge (not repeated). Each surface gets max(2, round(length / element_size)) edges; station[k]
// is the chord station x/c of points[k].
struct NacaOutline {
  std::vector<Point> points;
  std::vector<double> station;
  int n_upper = 0;
};
[[nodiscard]] NacaOutline naca_outline(const NacaGeometry& geometry);

// The outline as a shape, grown outwards by `clearance` (m, >= 0) along the vertex normals
// (mitred, the mitre limited to twice the clearance at the sharp trailing edge).
[[nodiscard]] Shape naca_shape(const NacaGeometry& geometry, double clearance = 0.0);

}  // namespace ghostfsi::geometry
