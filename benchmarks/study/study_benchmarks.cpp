// Design-study throughput (issue 14, item 7: the NT-33A point pipeline at >= 50,000 points per
// minute on this 2-core machine, >= 1.8x from 1 to 2 threads). The study is the shipped envelope
// (Newton trim, autodiff linearisation, modes, the bank loop's margins and disk margin); each
// iteration runs 400 of its points, records made but not written.
#include <benchmark/benchmark.h>

#include "galata/study/study.hpp"

namespace {

namespace st = galata::study;

void BM_EnvelopeStudyPoints(benchmark::State& state) {
  const st::Study s = st::LoadStudyFile(GALATA_SOURCE_DIR "/examples/studies/nt33a-envelope-study.yaml");
  st::RunOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.shard_count = 25;  // 400 points spread over the envelope
  o.include_timing = false;
  long points = 0, failed = 0;
  for (auto _ : state) {
    const st::RunSummary r = st::RunStudy(s, o, [](const nlohmann::json& j) { benchmark::DoNotOptimize(j.size()); });
    points += r.done;
    failed = r.failed;
  }
  state.SetItemsProcessed(points);
  state.counters["points_per_minute"] = benchmark::Counter(static_cast<double>(points) * 60.0, benchmark::Counter::kIsRate);
  state.counters["not_analysed"] = static_cast<double>(failed);
}
BENCHMARK(BM_EnvelopeStudyPoints)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
