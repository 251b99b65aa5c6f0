// A NACA 4-digit airfoil as a FEM body: `layers` rows of quadrilaterals just inside the
// surface polygon of geometry::naca_outline, for a rigid (or a stiff) body whose surface is
// what the fluid sees. The interior is left hollow: a rigid body's elements carry no physics,
// they only have to be valid and give the wetted edges their orientation.
#pragma once

#include "fem/mesh.hpp"
#include "geometry/naca.hpp"

namespace ghostfsi::fem {

struct NacaMeshOptions {
  int layers = 1;
  // Target depth of all layers together, m. Where the profile is thinner (towards the trailing
  // edge) or more curved (the nose) the depth shrinks locally, so no element inverts.
  double layer_thickness = 0.01;
};

// Nodes: the outline's vertices first (same order, so node k is outline point k), then one
// inner ring per layer. Edge groups: "wetted" (the surface, counter-clockwise from the trailing
// edge: upper surface to the nose, lower back), "upper", "lower", "inner" (the hollow's face)
// and "boundary" (both); every edge oriented with the body on its left, so the right-hand
// normal points out of the body, into the fluid. Node groups: "wetted", "leading_edge",
// "trailing_edge". Throws std::invalid_argument for bad options or an element that would
// not be strictly convex.
[[nodiscard]] Mesh naca_mesh(const geometry::NacaGeometry& geometry,
                             const NacaMeshOptions& options);

}  // namespace ghostfsi::fem
