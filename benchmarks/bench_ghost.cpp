// Cost of the ghost geometry per near-wall fluid particle: candidate test (19), visibility,
// subareas, subdivision and ghosts (20)-(22), for h = 1.3 dx (R = 2.6 dx), A_cr = 0.1 dx^2.
// Particles are drawn at random distances in (0, R) from a flat wall made of segments of
// length dx, and at random in the R x R square of a 90 degree concave corner; each scene also
// with its straight runs joined (GhostSegment::join). Counters: ns_per_particle and
// ghosts_per_particle (mean over the particle set); for the flat wall grad_along_rms, the RMS
// over the particles of sum VOL dW/dx of their ghosts (cubic spline, 1/dx), which the exact
// integral makes zero: the quadrature's error along the wall, what the nodes add to it.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "ghostfsi/kernels/ghost_particles.hpp"

namespace {

using namespace ghostfsi::kernels;

constexpr double kDx = 1.0;
constexpr double kR = 2.0 * 1.3 * kDx;
constexpr double kACr = 0.1 * kDx * kDx;
constexpr int kParticles = 1024;

// Segments of length dx from x0 to x1 along a line, fluid on the right of the walk.
void add_wall(std::vector<GhostSegment>& segs, Vec2 from, Vec2 to) {
  const Vec2 d = to - from;
  const int n = static_cast<int>(std::lround(norm(d) / kDx));
  for (int k = 0; k < n; ++k) {
    const Vec2 a = from + (static_cast<double>(k) / n) * d;
    const Vec2 b = from + (static_cast<double>(k + 1) / n) * d;
    segs.push_back({a, b, {0.0, 0.0}, {0.0, 0.0}, static_cast<int>(segs.size())});
  }
}

struct Scene {
  std::vector<GhostSegment> segs;  // what the particle's neighbouring cells would hold
  std::vector<Vec2> particles;
  bool flat = false;  // a wall along x: the ghosts' sum of dW/dx should vanish
};

Scene joined(Scene s) {
  for (auto& g : s.segs) g.join = 0;
  return s;
}

Scene flat_wall_scene() {
  Scene s;
  add_wall(s.segs, {4.0 * kDx, 0.0}, {-4.0 * kDx, 0.0});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> x(-0.5 * kDx, 0.5 * kDx), y(0.0, kR);
  for (int k = 0; k < kParticles; ++k) s.particles.push_back({x(rng), y(rng)});
  s.flat = true;
  return s;
}

Scene concave_corner_scene() {
  Scene s;
  add_wall(s.segs, {6.0 * kDx, 0.0}, {0.0, 0.0});
  add_wall(s.segs, {0.0, 0.0}, {0.0, 6.0 * kDx});
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, kR);
  for (int k = 0; k < kParticles; ++k) s.particles.push_back({u(rng), u(rng)});
  return s;
}

void run_ghosts(benchmark::State& state, const Scene& scene) {
  FixedList<Ghost, 2048> ghosts;
  CandidateList cands;
  long long n_ghosts = 0, n_particles = 0;
  if (scene.flat) {  // outside the timed loop
    const CubicSpline kernel(0.5 * kR);
    double sum2 = 0.0;
    for (const Vec2& xi : scene.particles) {
      (void)select_candidates(scene.segs.data(), static_cast<int>(scene.segs.size()), xi, kR,
                              cands);
      (void)make_ghosts(xi, kR, kACr, cands, ghosts);
      double gx = 0.0;
      for (const Ghost& g : ghosts) {
        const double r = norm(xi - g.x);
        gx += g.vol * (xi.x - g.x.x) * kernel.f(r, 1.0 / r);
      }
      sum2 += gx * gx;
    }
    state.counters["grad_along_rms"] = std::sqrt(sum2 / kParticles);
  }
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    for (const Vec2& xi : scene.particles) {
      (void)select_candidates(scene.segs.data(), static_cast<int>(scene.segs.size()), xi, kR,
                              cands);
      const GhostResult r = make_ghosts(xi, kR, kACr, cands, ghosts);
      if (r.status != GhostStatus::ok) state.SkipWithError(to_string(r.status));
      benchmark::DoNotOptimize(ghosts.begin());
      n_ghosts += ghosts.size();
    }
    n_particles += kParticles;
  }
  state.counters["ns_per_particle"] = benchmark::Counter(
      kParticles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["ghosts_per_particle"] =
      static_cast<double>(n_ghosts) / static_cast<double>(n_particles);
}

// Visibility alone (candidates and pieces), to see what the subdivision costs on top.
void run_pieces(benchmark::State& state, const Scene& scene) {
  CandidateList cands;
  PieceList pieces;
  long long n_pieces = 0, n_particles = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores): the benchmark loop
    for (const Vec2& xi : scene.particles) {
      (void)select_candidates(scene.segs.data(), static_cast<int>(scene.segs.size()), xi, kR,
                              cands);
      (void)visible_pieces(cands, xi, kR, pieces);
      benchmark::DoNotOptimize(pieces.begin());
      n_pieces += pieces.size();
    }
    n_particles += kParticles;
  }
  state.counters["ns_per_particle"] = benchmark::Counter(
      kParticles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pieces_per_particle"] =
      static_cast<double>(n_pieces) / static_cast<double>(n_particles);
}

void BM_GhostsFlatWall(benchmark::State& state) {
  run_ghosts(state, flat_wall_scene());
}
void BM_GhostsConcaveCorner(benchmark::State& state) {
  run_ghosts(state, concave_corner_scene());
}
void BM_GhostsFlatWallJoined(benchmark::State& state) {
  run_ghosts(state, joined(flat_wall_scene()));
}
void BM_GhostsConcaveCornerJoined(benchmark::State& state) {
  run_ghosts(state, joined(concave_corner_scene()));
}
void BM_PiecesFlatWall(benchmark::State& state) {
  run_pieces(state, flat_wall_scene());
}
void BM_PiecesConcaveCorner(benchmark::State& state) {
  run_pieces(state, concave_corner_scene());
}

BENCHMARK(BM_GhostsFlatWall);
BENCHMARK(BM_GhostsConcaveCorner);
BENCHMARK(BM_GhostsFlatWallJoined);
BENCHMARK(BM_GhostsConcaveCornerJoined);
BENCHMARK(BM_PiecesFlatWall);
BENCHMARK(BM_PiecesConcaveCorner);

}  // namespace

BENCHMARK_MAIN();
