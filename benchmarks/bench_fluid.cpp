// Micro-benchmarks of the fluid step's parts on the Taylor-Green lattice at 200 x 200
// (h = 1.3 dx, about 20 neighbours): ns per particle for the fluid pass, the neighbour build
// (bin + reorder) and the whole step, at the thread counts given by --benchmark args.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <string>

#include "case/case.hpp"
#include "integrator/simulation.hpp"
#include "sph/fluid_pass.hpp"

namespace {

ghostfsi::Case tg_case(int n) {
  return ghostfsi::load_case_file(std::string(GHOSTFSI_SOURCE_DIR) + "/cases/taylor_green.toml",
                                  {"fluid.dx=" + std::to_string(1.0 / n), "time.t_end=1000"});
}

// A state that has run 50 steps, so the lattice is no longer perfect.
ghostfsi::Simulation& warmed(int n) {
  static ghostfsi::Simulation* sim = nullptr;
  static int size = 0;
  if (sim == nullptr || size != n) {
    delete sim;
    sim = new ghostfsi::Simulation(tg_case(n));
    sim->initialise();
    for (int k = 0; k < 50; ++k) sim->step();
    size = n;
  }
  return *sim;
}

void BM_WholeStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto& sim = warmed(static_cast<int>(state.range(0)));
  for (auto _ : state) sim.step();
  const double n = static_cast<double>(sim.fluid().size());
  state.counters["ns_per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_NeighbourBuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto& sim = warmed(static_cast<int>(state.range(0)));
  auto grid = sim.grid();
  auto s = sim.fluid();
  ghostfsi::sph::PermuteScratch scratch;
  for (auto _ : state) {
    grid.bin(s.x.data(), s.y.data(), s.size());
    s.permute(grid.order(), scratch);
  }
  state.counters["ns_per_particle"] = benchmark::Counter(
      static_cast<double>(s.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_FluidPass(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  auto& sim = warmed(static_cast<int>(state.range(0)));
  const auto& c = sim.scene_case();
  const auto model = ghostfsi::sph::make_fluid_model(c.fluid);
  auto s = sim.fluid();
  const std::size_t n = s.size();
  std::vector<double> inv_rho(n), pr2(n), vol(n);
  for (std::size_t i = 0; i < n; ++i) {
    inv_rho[i] = 1.0 / s.rho[i];
    vol[i] = s.m[i] * inv_rho[i];
    pr2[i] = s.p[i] * inv_rho[i] * inv_rho[i];
  }
  const ghostfsi::sph::PairInputs in{s.x.data(),     s.y.data(), s.vx.data(),
                                     s.vy.data(),    s.m.data(), s.rho.data(),
                                     inv_rho.data(), vol.data(), pr2.data()};
  const ghostfsi::sph::PairOutputs out{s.ax.data(), s.ay.data(), s.drho.data(), s.shift_x.data(),
                                       s.shift_y.data()};
  ghostfsi::sph::FluidPassScratch scratch;
  for (auto _ : state) {
    ghostfsi::sph::compute_fluid_rates(c.fluid.kernel, sim.grid(), model, in, out, 1e-5, scratch);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

BENCHMARK(BM_FluidPass)
    ->Args({200, 1})
    ->Args({200, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_NeighbourBuild)
    ->Args({200, 1})
    ->Args({200, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_WholeStep)
    ->Args({200, 1})
    ->Args({200, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
