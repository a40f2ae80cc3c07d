// Rendering speed (issue 3: one 1600 x 1200 snapshot in under 0.5 s after the simulation).
// The frames are synthetic but of the paper's size: 2000 grains jittered on a lattice filling a
// 20 d wide silo, with an arch over the aperture. Whole-silo views draw every grain; aperture
// views draw the ~150 near the aperture.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "clogbox/frame.h"
#include "clogbox/geometry.h"
#include "clogbox/render/camera.h"
#include "clogbox/render/render.h"
#include "clogbox/render/scene.h"
#include "offscreen/offscreen_context.h"
#include "offscreen/offscreen_render.h"

namespace {

using namespace clogbox;

Frame paper_frame(Shape shape) {
  Frame f;
  f.geometry = make_grain_geometry(shape, SizeCriterion::kArea);
  f.width = 20;
  f.height = 180;
  f.wall_top = 180;
  f.aperture = 3.5;
  f.aperture_open = true;
  const double l = (f.width - f.aperture) / 2, r = (f.width + f.aperture) / 2;
  f.walls = {{{0, 0}, {0, 180}}, {{20, 0}, {20, 180}}, {{0, 0}, {l, 0}}, {{r, 0}, {20, 0}}};
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05), angle(0, 6.283);
  for (int i = 0; static_cast<int>(f.grains.size()) < 2000; ++i) {
    GrainState g;
    g.id = static_cast<int>(f.grains.size());
    g.x = 0.55 + (i % 19) * 1.05 + jitter(rng);
    g.y = 0.55 + (i / 19) * 1.05 + jitter(rng);
    if (g.y < 1 && g.x > l && g.x < r) continue;  // nothing under the arch
    g.angle = angle(rng);
    g.speed = std::abs(jitter(rng)) * 10;
    g.contacts = i % 7;
    g.in_arch = g.y < 2.2 && g.y > 1 && g.x > l - 0.5 && g.x < r + 0.5;
    if (g.in_arch) f.arch.push_back(g.id);
    f.grains.push_back(g);
  }
  f.phase = Phase::kClogged;
  return f;
}

void snapshot(benchmark::State& state, Shape shape, render::View view) {
  const Frame frame = paper_frame(shape);
  const render::Style style = render::default_style(1600, 1200);
  const int ss = static_cast<int>(state.range(0));
  for (auto _ : state) {
    render::Image img = offscreen::render_frame_offscreen(frame, view, style, 1600, 1200, ss);
    benchmark::DoNotOptimize(img.rgba.data());
  }
}

void BM_SnapshotApertureTriangles(benchmark::State& s) {
  snapshot(s, Shape::kTriangle, render::View::kAperture);
}
void BM_SnapshotSiloTriangles(benchmark::State& s) {
  snapshot(s, Shape::kTriangle, render::View::kSilo);
}
void BM_SnapshotApertureDisks(benchmark::State& s) {
  snapshot(s, Shape::kDisk, render::View::kAperture);
}
void BM_SnapshotSiloDisks(benchmark::State& s) { snapshot(s, Shape::kDisk, render::View::kSilo); }

// What one `clogbox snapshot` process pays: a new context each time (llvmpipe compiles its
// shaders per context) and new font textures, then the same 1600 x 1200 picture.
void BM_SnapshotApertureTrianglesNewContext(benchmark::State& state) {
  const Frame frame = paper_frame(Shape::kTriangle);
  const render::Style style = render::default_style(1600, 1200);
  const render::Camera cam =
      render::make_camera(render::View::kAperture, frame, {0, 0, 1600, 1200}, style);
  render::DrawList list;
  render::build_scene(frame, cam, style, list);
  for (auto _ : state) {
    auto context =
        offscreen::create_offscreen_context(offscreen::kBufferWidth, offscreen::kBufferHeight);
    render::GlRenderer renderer;
    render::RenderOptions options;
    options.drawable_width = context->width();
    options.drawable_height = context->height();
    render::Image img = render::render_to_image(list, 1600, 1200, renderer, options);
    renderer.release();
    benchmark::DoNotOptimize(img.rgba.data());
  }
}

// The CPU half alone: Frame -> DrawList for every grain of the silo.
void BM_BuildSceneSiloDisks(benchmark::State& state) {
  const Frame frame = paper_frame(Shape::kDisk);
  const render::Style style = render::default_style(1600, 1200);
  const render::Camera cam =
      render::make_camera(render::View::kSilo, frame, {0, 0, 1600, 1200}, style);
  for (auto _ : state) {
    render::DrawList list;
    render::build_scene(frame, cam, style, list);
    benchmark::DoNotOptimize(list.batches().data());
  }
}

}  // namespace

// Argument: the supersampling factor (3 is the default of every command).
BENCHMARK(BM_SnapshotApertureTriangles)
    ->Arg(3)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_SnapshotSiloTriangles)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SnapshotApertureDisks)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SnapshotSiloDisks)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SnapshotApertureTrianglesNewContext)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BuildSceneSiloDisks)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
