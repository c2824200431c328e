// Frame times of the C++ API on the built-in scenes.
#include <benchmark/benchmark.h>

#include "softlight/demo.hpp"
#include "softlight/scene.hpp"

namespace {

void demo_at(benchmark::State& state, int width, int height) {
  softlight::DemoScene demo = softlight::make_demo("default");
  softlight::RenderOptions options = demo.panels.front().options;
  options.width = width;
  options.height = height;
  options.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    softlight::Image image = softlight::render(demo.panels.front().scene, options);
    benchmark::DoNotOptimize(image.data());
  }
  state.counters["Mpixel/s"] = benchmark::Counter(static_cast<double>(width) * height / 1e6,
                                                  benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Demo1080p(benchmark::State& state) { demo_at(state, 1920, 1080); }
BENCHMARK(BM_Demo1080p)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
