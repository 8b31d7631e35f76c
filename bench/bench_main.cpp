// One Google Benchmark per scene: each iteration is one frame (render +
// glFinish); the "fps" counter is frames per second of wall-clock time (the
// reference renderer runs worker threads, so CPU time of this thread says little).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "scenes.h"

namespace {

void RunScene(benchmark::State& state, int scene) {
  if (!bench_scene_open(scene)) {
    state.SkipWithError("could not create and make current an OSMesa context");
    return;
  }
  bench_scene_frame(scene);  // warm-up: first-use allocation, shader compilation in Mesa
  for (auto _ : state) bench_scene_frame(scene);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  bench_scene_close();
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::fprintf(stderr, "%s: GL_RENDERER = %s; GL_VERSION = %s\n", argv[0], bench_renderer(),
               bench_version());
  benchmark::AddCustomContext("gl_renderer", bench_renderer());
  benchmark::AddCustomContext("gl_version", bench_version());
  for (int i = 0; i < bench_scene_count(); ++i) {
    benchmark::RegisterBenchmark(bench_scene_name(i),
                                 [i](benchmark::State& state) { RunScene(state, i); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
