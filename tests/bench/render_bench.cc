// Frames per second of the renderer on the two-robot fixture (40 primitives per
// robot), split into draw, read-back and PNG encode, and the pipelined total
// (draw + read-back here, encode on PngSequenceWriter's worker).
//
//   build/tests/bench/render_bench                       # medians of 5 runs
//   build/tests/bench/render_bench --benchmark_filter=Pipelined
//
// Arguments of each benchmark: width, height, MSAA samples.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <system_error>

#include "../render/two_robot_scene.h"
#include "naobox/render/png_writer.h"
#include "naobox/render/renderer.h"

namespace naobox::render {
namespace {

// llvmpipe compiles shaders on first use, and the first frames also fault in
// the buffers: keep them out of the timings.
constexpr int kWarmUpFrames = 20;

RenderOptions Options(const benchmark::State& state, bool profile) {
  RenderOptions options;
  options.width = static_cast<int>(state.range(0));
  options.height = static_cast<int>(state.range(1));
  options.msaa_samples = static_cast<int>(state.range(2));
  options.profile = profile;
  return options;
}

// Advances the scene time so that the orbit-independent presets still see a
// changing overlay, as in a real sequence.
void Step(Scene* scene) { scene->time_s += 1.0 / 30.0; }

void WarmUp(Renderer* renderer, Scene* scene, Image* image) {
  for (int i = 0; i < kWarmUpFrames; ++i) {
    renderer->Render(*scene, image);
    Step(scene);
  }
}

void SetFps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Where a frame's time goes, with a GL sync between draw and read-back
// (RenderOptions::profile); the counters are per-frame milliseconds.
void BM_Split(benchmark::State& state) {
  Renderer renderer(Options(state, /*profile=*/true));
  Scene scene = testing::MakeTwoRobotScene();
  Image image;
  WarmUp(&renderer, &scene, &image);
  double draw_ms = 0.0, read_back_ms = 0.0, overlay_ms = 0.0;
  for (auto _ : state) {
    renderer.Render(scene, &image);
    Step(&scene);
    draw_ms += 1e3 * renderer.last_timing().draw_s;
    read_back_ms += 1e3 * renderer.last_timing().read_back_s;
    overlay_ms += 1e3 * renderer.last_timing().overlay_s;
  }
  state.counters["draw_ms"] = benchmark::Counter(draw_ms, benchmark::Counter::kAvgIterations);
  state.counters["read_back_ms"] =
      benchmark::Counter(read_back_ms, benchmark::Counter::kAvgIterations);
  state.counters["overlay_ms"] = benchmark::Counter(overlay_ms, benchmark::Counter::kAvgIterations);
  SetFps(state);
}

// Draw + read-back + overlay as one Render call, without the profiling sync.
void BM_Render(benchmark::State& state) {
  Renderer renderer(Options(state, /*profile=*/false));
  Scene scene = testing::MakeTwoRobotScene();
  Image image;
  WarmUp(&renderer, &scene, &image);
  for (auto _ : state) {
    renderer.Render(scene, &image);
    Step(&scene);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  SetFps(state);
}

void BM_EncodePng(benchmark::State& state) {
  Renderer renderer(Options(state, /*profile=*/false));
  Scene scene = testing::MakeTwoRobotScene();
  Image image;
  renderer.Render(scene, &image);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = EncodePng(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_kB"] = static_cast<double>(bytes) / 1000.0;
  SetFps(state);
}

std::filesystem::path BenchDirectory() {
  return std::filesystem::temp_directory_path() / "naobox_render_bench";
}

// Everything on one thread: draw, read back, encode, write the file.
void BM_Sequential(benchmark::State& state) {
  Renderer renderer(Options(state, /*profile=*/false));
  Scene scene = testing::MakeTwoRobotScene();
  Image image;
  WarmUp(&renderer, &scene, &image);
  std::filesystem::create_directories(BenchDirectory());
  const std::filesystem::path path = BenchDirectory() / "sequential.png";
  for (auto _ : state) {
    renderer.Render(scene, &image);
    Step(&scene);
    WritePng(path, image);
  }
  SetFps(state);
}

// Each frame is drawn while the previous one encodes. (`naobox run` also
// draws off its own thread, in FramePipeline, so that the physics goes on.)
void BM_Pipelined(benchmark::State& state) {
  Renderer renderer(Options(state, /*profile=*/false));
  Scene scene = testing::MakeTwoRobotScene();
  Image image;
  WarmUp(&renderer, &scene, &image);
  PngSequenceWriter writer(BenchDirectory());
  for (auto _ : state) {
    renderer.Render(scene, &image);
    Step(&scene);
    image = writer.Write(std::move(image));
  }
  writer.Finish();  // the last frame's encode belongs to the run
  SetFps(state);
  std::error_code ignored;
  std::filesystem::remove_all(BenchDirectory(), ignored);
}

void Repeat(benchmark::internal::Benchmark* bench) {
  bench->ArgNames({"w", "h", "msaa"});
  bench->Repetitions(5);
  bench->ReportAggregatesOnly(true);
  bench->MinTime(0.3);
  bench->Unit(benchmark::kMillisecond);
}

void Sizes(benchmark::internal::Benchmark* bench) {
  for (int samples : {1, 4}) {
    bench->Args({640, 480, samples});
    bench->Args({1280, 720, samples});
  }
  Repeat(bench);
}

BENCHMARK(BM_Split)->Apply(Sizes)->UseRealTime();
BENCHMARK(BM_Render)->Apply(Sizes)->UseRealTime();
BENCHMARK(BM_EncodePng)->Args({640, 480, 1})->Args({1280, 720, 1})->Apply(Repeat)->UseRealTime();
BENCHMARK(BM_Sequential)->Apply(Sizes)->UseRealTime();
BENCHMARK(BM_Pipelined)->Apply(Sizes)->UseRealTime();

}  // namespace
}  // namespace naobox::render
