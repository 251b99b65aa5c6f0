// The Turek-Hron CSM bar as a structure-only scene (40 x 4 SVK elements, clamped to the
// cylinder, gravity 2 m/s^2), shared by the FEM regression and the MPI FEM tests.
#pragma once

#include <utility>

#include "fem/meshers.hpp"
#include "fem/selection.hpp"
#include "fem/structure_spec.hpp"

namespace ghostfsi::fem::testing {

inline StructureSpec csm_bar(double damping = 0.0) {
  StructureSpec spec;
  spec.damping = damping;
  spec.gravity = {0.0, -2.0};
  BodySpec bar;
  bar.name = "bar";
  bar.mesh = turek_hron_bar_mesh(40, 4);
  bar.material = {MaterialModel::kSaintVenantKirchhoff, 1000.0, 1.4e6, 0.4};
  bar.clamped = nodes_in_circle(bar.mesh, {0.2, 0.2}, 0.0500001);
  spec.bodies.push_back(std::move(bar));
  return spec;
}

}  // namespace ghostfsi::fem::testing
