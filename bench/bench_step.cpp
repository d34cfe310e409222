// Google Benchmarks of the hot path on the reference workload (shared/bench): the contact kernel
// alone and a whole step. Figures are body-steps (or pair evaluations) per second; compare them as
// ratios within one run, the machine is shared.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "engine/simulation.hpp"
#include "io/scenario_yaml.hpp"

namespace {

std::unique_ptr<clod::Simulation> reference_bed() {
  const std::string file = std::string(CLOD_SOURCE_DIR) + "/examples/bench/settled_bed.yaml";
  if (!std::filesystem::exists(std::string(CLOD_SOURCE_DIR) +
                               "/../shared/bench/settled_bed_20000.csv")) {
    return nullptr;
  }
  return std::make_unique<clod::Simulation>(clod::load_scenario(file).scenario);
}

void BM_ContactKernel(benchmark::State& state) {
  auto sim = reference_bed();
  if (!sim) {
    state.SkipWithError("shared/bench/settled_bed_20000.csv not found");
    return;
  }
  for (auto _ : state) sim->recompute_contacts();
  state.counters["pairs"] = static_cast<double>(sim->pairs().size());
  state.counters["contacts"] = static_cast<double>(sim->contact_count());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim->pairs().size()));
}
BENCHMARK(BM_ContactKernel)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Step(benchmark::State& state) {
  auto sim = reference_bed();
  if (!sim) {
    state.SkipWithError("shared/bench/settled_bed_20000.csv not found");
    return;
  }
  for (auto _ : state) sim->step();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(sim->bodies().size()));
  state.counters["body_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * static_cast<std::int64_t>(sim->bodies().size())),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Step)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

namespace {

// The floor of the force stage: the distance test of every candidate pair, nothing else.
void BM_PairScan(benchmark::State& state) {
  auto sim = reference_bed();
  if (!sim) {
    state.SkipWithError("shared/bench/settled_bed_20000.csv not found");
    return;
  }
  const auto& pairs = sim->pairs();
  const auto& hot = sim->spheres().hot;
  for (auto _ : state) {
    std::int64_t touching = 0;
    for (std::size_t i = 0; i + 1 < pairs.begin.size(); ++i) {
      const clod::SphereHot& hi = hot[i];
      for (std::int32_t p = pairs.begin[i]; p < pairs.begin[i + 1]; ++p) {
        const clod::SphereHot& hj =
            hot[static_cast<std::size_t>(pairs.j[static_cast<std::size_t>(p)])];
        const double reach = hi.radius + hj.radius;
        touching += clod::norm2(hi.position - hj.position) < reach * reach ? 1 : 0;
      }
    }
    benchmark::DoNotOptimize(touching);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs.size()));
}
BENCHMARK(BM_PairScan)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
