// The mirror particle pass, after the multiple boundary tangent (MBT) method of Yildiz, Rook &
// Suleman (2009), the baseline Long et al. (2017) compare with in sections 7.1-7.2, on the same
// wall segments as the ghost pass: for every fluid particle i near a wall, the boundary tangent
// lines of its candidate segments (19); i and the fluid neighbours it sees are mirrored across
// them, and each image hidden by the walls inside i's support is a mirror particle with its
// source's mass, density and pressure (hydrostatically corrected, (28)-(29)) and the wall's
// velocity condition. The mirror particles enter continuity (6), momentum (7)-(9), displacement
// (12) and the density-correction sums exactly as ghosts do (boundary_particle.hpp), and the force
// of each goes, with the opposite sign, to the segment it lies behind (26)-(27).
//
// Taken from Yildiz et al.: mirroring of the fluid particles in the support of i across the
// tangent of the boundary at its closest point, several tangents where i sees a corner, mirror
// particles carrying the state of their sources, no-slip velocity 2 v_wall - v_j.
// Chosen here (not reconstructible from what we have of the paper):
//  - A corner is a vertex where the wall turns by more than 45 degrees. Between corners the
//    candidates form one face, and its tangent is the line of its candidate nearest to i: the
//    tangent at the closest point. A flat wall gives one line, a tank corner two, a round nose
//    of short segments one, a trailing edge's wedge two. (Every segment's own line as a
//    tangent, tried first, partitions the region behind a curved wall among the segments by
//    nearness; most images then fall in another segment's part and are dropped. Near the
//    airfoil's leading edge a particle kept 8 images and was pulled into the wall at 200 m/s^2.)
//  - i itself is one of its sources: its own image is its nearest mirror particle.
//  - An image is kept only if the candidate segment nearest to it lies on the tangent that made
//    it. This partitions the region beyond the walls among the tangents, so no region is
//    represented twice: at a convex corner, where the half-planes beyond two tangents overlap,
//    each image counts only on its own side of the bisector.
//  - Only the tangents of candidates i sees (at their point nearest to i), only sources i sees
//    (the fluid pass's line of sight), and only images the walls hide from
//    i, which is where its support is truncated. Behind a tangent's line is not enough on a
//    curved polyline: past the end of its segment the line runs on into the fluid around a
//    round nose, and a source on the far side of the nose reflected into the fluid i sees
//    (the test counts 1492 such images around circles of r = dx / 2 and 1.5 dx; the airfoil
//    blew up at its leading edge at once). Behind a thin plate, the images of i's own side land
//    beyond the far face, hidden from i, and are kept. At a wedge's tip (the airfoil's trailing
//    edge) the far face's line passes beside particles on the near side; its images made a
//    particle's pressure swing by 10^5 Pa within 2 ms and shot it out (cases/naca_still.toml).
//  - At a concave corner the gap beyond both walls that no single image reaches (the diagonal
//    quadrant of a tank corner) is filled by double reflection across the two tangents, one
//    order per pair, only in the gap behind a vertex where the two lines' segments meet and
//    behind neither segment's own extent. On the airfoil's gently concave lower surface every
//    pair of segments is a concave corner; without the vertex rule the double images of one
//    source, from 24 pairs, piled up at the trailing edge's tip (cases/naca_still.toml).
//    Without it the corner particle, missing a quadrant of support, is pushed into the corner
//    and leaves the tank through the floor (still water, t = 0.35 s, measured).
//  - The force of a mirror particle goes to that nearest segment; its wall velocity is the
//    one at the image's foot on it.
#pragma once

#include "boundary/ghost_pass.hpp"
#include "ghostfsi/kernels/ghost_geometry.hpp"

namespace ghostfsi::boundary {

// A boundary tangent line: a point on it, the unit normal into the fluid, and the midpoint of
// the first candidate on it (which side of another line the wall itself lies on).
struct Tangent {
  kernels::Vec2 a, n, mid;
};
using TangentList = kernels::FixedList<Tangent, kernels::kMaxCandidates>;

// Neighbouring segments that turn by more than this (45 degrees) meet at a corner.
inline constexpr double kCornerCos = 0.70710678118654752;

// The boundary tangents of the candidates as seen from x_i: one per face, a face being the
// collinear candidates and the neighbours at a vertex that turn by less than the corner angle,
// its line that of its candidate nearest to x_i. tangent_of[s] is candidate s's tangent.
void boundary_tangents(const kernels::CandidateList& cands, kernels::Vec2 xi, TangentList& out,
                       int* tangent_of);

// The wetted segments around particle i, whichever way they face (WallSegments::
// segments_around): what hides a point from i, which the candidates alone cannot tell, since
// those are only the segments that face i.
struct WallsAround {
  const kernels::GhostSegment* segs;
  int n;
};

// True if the walls hide x from x_i: the line between them crosses a segment, through its ends
// too (crosses<true> of line_of_sight.hpp; the fluid pass cuts a pair on proper crossings).
bool hidden(const WallsAround& walls, kernels::Vec2 xi, kernels::Vec2 x);

// Drops the candidates whose point nearest x_i the walls hide from x_i: the tangents are those
// of the boundary i sees. Near a wedge's tip, the far face's line can pass beside a particle
// on the near side, which is then in front of that face without seeing it.
void keep_visible_candidates(const WallsAround& walls, kernels::Vec2 xi,
                             kernels::CandidateList& cands);

// A mirror particle's place: position, the candidate it lies behind, its foot on it in [0, 1].
struct MirrorImage {
  kernels::Vec2 x;
  int segment;
  double t_foot;
};

// The image of source x_j across tangent `t` if it is one of i's mirror particles: x_j on the
// fluid side, the image inside the support (|x_i - image|^2 < R2), the candidate nearest the
// image on tangent t, and the image hidden from x_i by the walls.
bool mirror_image(kernels::Vec2 xi, kernels::Vec2 xj, double R2,
                  const kernels::CandidateList& cands, const TangentList& tangents,
                  const int* tangent_of, int t, const WallsAround& walls, MirrorImage& out);

// The double image of x_j across tangents t1 then t2 if it is one of i's mirror particles at
// a concave corner: each tangent's wall in front of the other's line (never on a convex body,
// whose every segment lies behind every other's line), a candidate of one line ending where one
// of the other begins, x_j in front of both lines, the image behind both, in the gap behind
// that vertex (past the end of the one, before the start of the other), inside the support,
// behind no candidate within its extent (where single images already are), and hidden from
// x_i. Its force goes to the candidate nearest to it.
bool corner_image(kernels::Vec2 xi, kernels::Vec2 xj, double R2,
                  const kernels::CandidateList& cands, const TangentList& tangents,
                  const int* tangent_of, int t1, int t2, const WallsAround& walls,
                  MirrorImage& out);

// Adds the mirror particles' terms to out (rates and displacement) and fills ws.seg_fx/fy and
// the density-correction sums, as ghost_pass does; ws.ghosts_made counts mirror particles.
// Throws SimulationError when a particle has more candidates than the list holds.
void mirror_pass(KernelKind kind, const parallel::CellGrid& grid, const WallSegments& walls,
                 const sph::FluidModel& model, const GhostPassInputs& in,
                 const sph::PairOutputs& out, const std::int64_t* ids, GhostWorkspace& ws);

}  // namespace ghostfsi::boundary
