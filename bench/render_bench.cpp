// Frame times of the C++ API on the built-in demo and the benchmark scenes.
#include <benchmark/benchmark.h>

#include <cmath>

#include "scenes.hpp"
#include "tools/demo.hpp"
#include "softlight/scene.hpp"

namespace {

using namespace softlight;

void run(benchmark::State& state, const Scene& scene, RenderOptions options) {
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    Image image = render(scene, options);
    benchmark::DoNotOptimize(image.data());
  }
  state.counters["Mpixel/s"] = benchmark::Counter(static_cast<double>(options.width) * options.height / 1e6,
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

RenderOptions hd(ShadingMode mode) {
  RenderOptions o;
  o.width = 1920;
  o.height = 1080;
  o.shading = mode;
  o.viewer = Viewer::kInfinite;
  return o;
}

void BM_Demo1080p(benchmark::State& state) {
  DemoScene demo = make_demo("default");
  RenderOptions o = demo.panels.front().options;
  o.width = 1920;
  o.height = 1080;
  run(state, demo.panels.front().scene, o);
}
BENCHMARK(BM_Demo1080p)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S1FillPhong(benchmark::State& state) { run(state, bench::fill_scene(), hd(ShadingMode::kPhong)); }
BENCHMARK(BM_S1FillPhong)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S2FillGouraud(benchmark::State& state) { run(state, bench::fill_scene(), hd(ShadingMode::kGouraud)); }
BENCHMARK(BM_S2FillGouraud)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_S3GridGouraud(benchmark::State& state) { run(state, bench::grid_scene(), hd(ShadingMode::kGouraud)); }
BENCHMARK(BM_S3GridGouraud)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
