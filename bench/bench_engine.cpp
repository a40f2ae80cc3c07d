// Engine cost against bare Box2D, in the same process and run (issue 2, item 6).
//   step/<shape>:       one engine step of a settled 2000-grain silo discharging, vs the same
//                       scene built and stepped with bare Box2D calls
//   avalanche/<shape>:  a whole discharge (open, flow, clog window) through the engine vs a bare
//                       Box2D loop applying the same rules with the minimum of bookkeeping;
//                       five repetitions, compared by their medians
//   knob/<knob>/<shape>: one engine step with one of Box2D 2.1's emulated rules switched on,
//                       vs the engine's default step on the same settled silo (what a study arm
//                       with that knob costs; the physics differ, so this is a cost per step)
//   batch/threads:      avalanches per second with 1 and 2 worker threads
// Ratios are printed after the Google Benchmark table.
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>

#include "bare_silo.h"
#include "clogbox/batch.h"
#include "clogbox/geometry.h"
#include "clogbox/simulation.h"

using namespace clogbox;
using bench::bare_discharge;
using bench::BareWorld;

namespace {

std::map<std::string, double> g_seconds;  // benchmark name -> seconds per iteration
std::mutex g_mutex;
void record(const std::string& name, double seconds) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_seconds[name] = seconds;
}

Config paper_config(Shape shape) {
  Config c;  // the paper's silo: 2000 grains, 20 x 180 d
  c.shape = shape;
  c.aperture = 3.5;
  return c;
}

// A medium silo for whole avalanches, so the benchmark finishes in minutes on 2 cores.
Config avalanche_config(Shape shape) {
  Config c = paper_config(shape);
  c.grains = 600;
  c.height = 60;
  c.clog_timeout = 2.0;
  return c;
}

const Packing& settled(const Config& c) {
  static std::map<std::pair<int, int>, Packing> cache;
  auto key = std::make_pair(int(c.shape), c.grains);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, settle_packing(c, 1)).first;
  return it->second;
}

void BM_StepEngine(benchmark::State& state, Shape shape) {
  const Config c = paper_config(shape);
  Simulation sim(c, 1);
  sim.load(settled(c));
  sim.open_aperture();
  for (auto _ : state) sim.step();
}

// The emulated rules of Box2D 2.1 that do work outside Box2D's step (a study knob each).
struct Knob {
  const char* name;
  void (*apply)(Config&);
};
const Knob kKnobs[] = {
    {"position-tolerance-1.5", [](Config& c) { c.position_tolerance = 1.5; }},
    {"reference-face-hill-climb", [](Config& c) { c.reference_face = ReferenceFace::kHillClimb; }},
    {"block-solver-limit-100", [](Config& c) { c.block_solver_limit = 100; }},
};

void BM_StepKnob(benchmark::State& state, Shape shape, const Knob* knob) {
  Config c = paper_config(shape);
  const Packing& p = settled(c);  // the default's packing: the same scene as step/engine
  knob->apply(c);
  Simulation sim(c, 1);
  sim.load(p);
  sim.open_aperture();
  for (auto _ : state) sim.step();
}

void BM_StepBare(benchmark::State& state, Shape shape) {
  const Config c = paper_config(shape);
  BareWorld bw(c, settled(c));
  for (auto _ : state) bw.step(c);
}

void BM_AvalancheEngine(benchmark::State& state, Shape shape) {
  const Config c = avalanche_config(shape);
  const Packing& p = settled(c);
  int64_t steps = 0;
  for (auto _ : state) steps = discharge_packing(c, p, 1).discharge_steps;
  state.counters["steps"] = double(steps);
}

void BM_AvalancheBare(benchmark::State& state, Shape shape) {
  const Config c = avalanche_config(shape);
  const Packing& p = settled(c);
  int64_t steps = 0;
  for (auto _ : state) steps = bare_discharge(c, p);
  state.counters["steps"] = double(steps);
  // Same scene, same rules: the bare loop must take exactly the engine's steps.
  if (steps != discharge_packing(c, p, 1).discharge_steps)
    state.SkipWithError("bare Box2D and the engine took different numbers of steps");
}

void BM_BatchThroughput(benchmark::State& state) {
  Config c = avalanche_config(Shape::kDisk);
  c.grains = 300;
  c.height = 30;
  c.clog_timeout = 1.0;
  Sweep sweep{{Shape::kDisk}, {2.5}, 8};
  const auto units = plan_work(sweep, ShardSpec{});
  for (auto _ : state) run_batch(c, units, int(state.range(0)), BatchCallbacks{});
  state.counters["avalanches/s"] =
      benchmark::Counter(double(count_runs(units)), benchmark::Counter::kIsIterationInvariantRate);
}

struct Collector : benchmark::ConsoleReporter {
  void ReportRuns(const std::vector<Run>& runs) override {
    // Single-threaded cases compare CPU time (robust on a shared machine); the thread-scaling
    // case is registered with UseRealTime, where wall time is the point.
    // A repeated case (the whole discharges) is recorded by its median, under the name of one
    // repetition, so that its ratio is a ratio of medians.
    for (const Run& r : runs) {
      const bool real = r.benchmark_name().find("real_time") != std::string::npos;
      const double t = real ? r.GetAdjustedRealTime() : r.GetAdjustedCPUTime();
      if (r.run_type == Run::RT_Iteration && r.repetitions <= 1) record(r.benchmark_name(), t);
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        record(r.run_name.str(), t);
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

void print_ratio(const char* label, const std::string& num, const std::string& den) {
  if (!g_seconds.count(num) || !g_seconds.count(den)) return;
  std::printf("%-34s %.3f\n", label, g_seconds[num] / g_seconds[den]);
}

// A whole discharge is a few seconds, so a case has only a few iterations; one run of it scatters
// by several percent with the machine's other work. Five repetitions and their median make the
// ratio stable to about 1% (run with --benchmark_enable_random_interleaving=true to alternate the
// engine and bare Box2D repetitions, so that a slow spell of the machine falls on both).
constexpr int kDischargeRepetitions = 5;

// Every step case times the same steps, the first kSteps after the opening of the same settled
// packing (the cost of a step changes as the silo empties and clogs), three times, by the median.
constexpr int kSteps = 400;
constexpr int kStepRepetitions = 3;
void step_case(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)
      ->Iterations(kSteps)
      ->Repetitions(kStepRepetitions)
      ->ReportAggregatesOnly(true);
}
const std::string kStepSuffix =
    "/iterations:" + std::to_string(kSteps) + "/repeats:" + std::to_string(kStepRepetitions);

}  // namespace

int main(int argc, char** argv) {
  const Shape shapes[] = {Shape::kDisk, Shape::kSquare, Shape::kTriangle};
  for (Shape s : shapes) {
    const std::string n = shape_name(s);
    benchmark::RegisterBenchmark(("step/engine/" + n).c_str(), BM_StepEngine, s)->Apply(step_case);
    benchmark::RegisterBenchmark(("step/bare/" + n).c_str(), BM_StepBare, s)->Apply(step_case);
  }
  const Shape knob_shapes[] = {Shape::kSquare, Shape::kHeptagon};
  for (Shape s : knob_shapes) {
    if (s == Shape::kHeptagon)  // squares' default step is registered above
      benchmark::RegisterBenchmark("step/engine/heptagon", BM_StepEngine, s)->Apply(step_case);
    for (const Knob& k : kKnobs)
      benchmark::RegisterBenchmark(("knob/" + std::string(k.name) + "/" + shape_name(s)).c_str(),
                                   BM_StepKnob, s, &k)
          ->Apply(step_case);
  }
  for (Shape s : shapes) {
    const std::string n = shape_name(s);
    benchmark::RegisterBenchmark(("avalanche/engine/" + n).c_str(), BM_AvalancheEngine, s)
        ->Unit(benchmark::kSecond)
        ->Iterations(2)
        ->Repetitions(kDischargeRepetitions)
        ->ReportAggregatesOnly(true);
    benchmark::RegisterBenchmark(("avalanche/bare/" + n).c_str(), BM_AvalancheBare, s)
        ->Unit(benchmark::kSecond)
        ->Iterations(2)
        ->Repetitions(kDischargeRepetitions)
        ->ReportAggregatesOnly(true);
  }
  benchmark::RegisterBenchmark("batch/threads", BM_BatchThroughput)
      ->Arg(1)
      ->Arg(2)
      ->Unit(benchmark::kSecond)
      ->Iterations(1)
      ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  Collector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nRatios of CPU time (engine / bare Box2D; 1.00 = no overhead)\n");
  for (Shape s : shapes) {
    const std::string n = shape_name(s);
    print_ratio(("step " + n).c_str(), "step/engine/" + n + kStepSuffix,
                "step/bare/" + n + kStepSuffix);
    const std::string repeated = "/iterations:2/repeats:" + std::to_string(kDischargeRepetitions);
    print_ratio(("avalanche " + n + " (medians)").c_str(), "avalanche/engine/" + n + repeated,
                "avalanche/bare/" + n + repeated);
  }
  std::printf("\nRatios of CPU time per step (engine with the knob / engine's default)\n");
  for (Shape s : knob_shapes)
    for (const Knob& k : kKnobs) {
      const std::string n = shape_name(s);
      print_ratio((std::string(k.name) + " " + n).c_str(),
                  "knob/" + std::string(k.name) + "/" + n + kStepSuffix,
                  "step/engine/" + n + kStepSuffix);
    }
  if (g_seconds.count("batch/threads/1/iterations:1/real_time") &&
      g_seconds.count("batch/threads/2/iterations:1/real_time"))
    std::printf("%-34s %.3f\n", "batch throughput 2 threads / 1",
                g_seconds["batch/threads/1/iterations:1/real_time"] /
                    g_seconds["batch/threads/2/iterations:1/real_time"]);
  benchmark::Shutdown();
}
