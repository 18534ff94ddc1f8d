// galata-study-mpi: `galata study run` on MPI ranks (ADR 0015). Rank 0 hands out chunks of
// points (under continuation, of lines) on request and works on them itself between requests; every rank appends its own
// records file (records-rank-R-of-N.jsonl, flushed per point), so `galata study merge` of the
// folder gives the same records as a threaded run. One thread per rank: start more ranks.
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>

#include "galata/core/errors.hpp"
#include "galata/study/records.hpp"
#include "galata/study/study.hpp"

namespace {

namespace fs = std::filesystem;
namespace st = galata::study;

constexpr int kRequest = 1, kDone = 2, kChunk = 3;

std::atomic<bool> g_stop{false};
extern "C" void OnStop(int) { g_stop = true; }

struct Options {
  std::string study, output, shard = "1/1";
  int threads = 1;
  bool resume = false, omit_timing = false;
};

int Run(const Options& o, int rank, int size) {
  const st::Study s = st::LoadStudyFile(o.study);
  const st::Shard shard = st::ParseShard(o.shard);
  const int shard_index = shard.index, shard_count = shard.count;
  if (o.threads != 1) throw std::invalid_argument("--threads: galata-study-mpi runs one thread per rank; start more ranks instead");
  const fs::path dir(o.output);
  const std::string tag = shard_count == 1 ? "" : "shard-" + std::to_string(shard_index + 1) + "-of-" + std::to_string(shard_count) + "-";
  const fs::path mine = dir / ("records-" + tag + "rank-" + std::to_string(rank + 1) + "-of-" + std::to_string(size) + ".jsonl");
  // Rank 0 decides whether the folder may be used; every rank learns the answer.
  int verdict = 0;  // 0: go, 1: holds records without --resume, 2: another study's records
  const fs::path manifest_path = dir / "study.json";
  if (rank == 0) {
    const bool has = fs::exists(dir) && !st::RecordFilesIn(dir.string()).empty();
    if (has && !o.resume) {
      verdict = 1;
    } else if (has) {
      if (!st::IsManifestOf(manifest_path.string(), s)) verdict = 2;
    } else {
      fs::create_directories(dir);
      std::ofstream(manifest_path) << st::Manifest(s, o.shard, size).dump(2) << "\n";
    }
  }
  MPI_Bcast(&verdict, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (verdict == 1) throw std::invalid_argument("--output: " + dir.string() + " already holds records; --resume completes them");
  if (verdict == 2)
    throw std::invalid_argument("--resume: the records in " + dir.string() + " are not of this study file and model (" +
                                manifest_path.string() + " differs); give another --output");
  // Each rank cuts its own half-written last line; then rank 0 reads what every rank finished.
  (void)st::ScanRecordFile(mine.string(), true, [](const nlohmann::json&, std::uint64_t, std::size_t) {});
  MPI_Barrier(MPI_COMM_WORLD);
  std::FILE* file = std::fopen(mine.string().c_str(), "ab");
  if (file == nullptr) throw std::runtime_error("cannot append to " + mine.string());
  std::signal(SIGINT, OnStop);
  std::signal(SIGTERM, OnStop);
  // Every rank reads what is already recorded (the folder is shared), so that any rank can run
  // any unit: a point, or under continuation a line whose points run in order.
  st::ResumeState state;
  try {
    state = st::ReadResumeState(s, st::RecordFilesIn(dir.string()));
  } catch (const std::exception& e) {  // the same on every rank; they stop together
    if (rank == 0) std::cerr << "galata-study-mpi: " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 2);
  }
  long done = 0, failed = 0;
  auto run_unit = [&](long u) {
    st::RunUnit(s, u, state.finished, state.recorded_trim, !o.omit_timing, &g_stop, [&](const nlohmann::json& record) {
      const std::string line = st::RecordLine(record);
      if (std::fwrite(line.data(), 1, line.size(), file) != line.size() || std::fflush(file) != 0)
        throw std::runtime_error("cannot write " + mine.string());
      ++done;
      if (record["status"] != "analysed") ++failed;
      return true;
    });
  };
  long planned = 0, skipped = 0;
  if (rank == 0) {
    const std::vector<long> todo = st::OpenUnits(s, state.finished, shard_index, shard_count, planned, skipped);
    const std::size_t chunk = std::clamp<std::size_t>(todo.size() / (static_cast<std::size_t>(size) * 16), 1, 64);
    std::size_t next = 0;
    int active = size - 1;
    auto serve = [&](bool block) {
      int flag = 0;
      MPI_Status status;
      if (block) {
        MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        flag = 1;
      } else {
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      }
      if (!flag) return false;
      int dummy = 0;
      MPI_Recv(&dummy, 1, MPI_INT, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == kDone) {
        --active;
        return true;
      }
      const std::size_t end = g_stop ? next : std::min(todo.size(), next + chunk);
      const std::vector<long> units(todo.begin() + static_cast<long>(next), todo.begin() + static_cast<long>(end));
      next = end;
      MPI_Send(units.data(), static_cast<int>(units.size()), MPI_LONG, status.MPI_SOURCE, kChunk, MPI_COMM_WORLD);
      if (units.empty()) --active;
      return true;
    };
    while (next < todo.size() && !g_stop) {
      while (serve(false)) {
      }
      if (next < todo.size() && !g_stop) run_unit(todo[next++]);
    }
    while (active > 0) serve(true);
  } else {
    for (;;) {
      int dummy = 0;
      if (g_stop) {
        MPI_Send(&dummy, 1, MPI_INT, 0, kDone, MPI_COMM_WORLD);
        break;
      }
      MPI_Send(&dummy, 1, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
      MPI_Status status;
      MPI_Probe(0, kChunk, MPI_COMM_WORLD, &status);
      int count = 0;
      MPI_Get_count(&status, MPI_LONG, &count);
      std::vector<long> units(static_cast<std::size_t>(count));
      MPI_Recv(units.data(), count, MPI_LONG, 0, kChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (units.empty()) break;
      for (long u : units) run_unit(u);
    }
  }
  std::fclose(file);
  long totals[2] = {done, failed}, sums[2] = {0, 0};
  MPI_Reduce(totals, sums, 2, MPI_LONG, MPI_SUM, 0, MPI_COMM_WORLD);
  int stopped = g_stop ? 1 : 0, any_stopped = 0;
  MPI_Allreduce(&stopped, &any_stopped, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (rank != 0) return any_stopped ? 1 : 0;
  (void)st::WriteSorted(st::RecordFilesIn(dir.string()), "", (dir / ("summary-" + tag + "mpi.csv")).string());
  std::cout << "study " << s.path << ": " << planned << " points in this shard on " << size << " ranks, " << sums[0] << " run now, "
            << skipped << " already recorded, " << sums[1] << " not analysed (each with its status and reason)\n";
  if (any_stopped || skipped + sums[0] < planned) {
    std::cerr << "galata-study-mpi: interrupted; run again with --resume to complete it\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  CLI::App app("galata-study-mpi: galata study run on MPI ranks (rank 0 hands out chunks of points)", "galata-study-mpi");
  Options o;
  app.add_flag("--omit-timing", o.omit_timing, "Leave wall-clock times out of the records");
  app.add_option("--study", o.study, "Study file (YAML)")->required();
  app.add_option("--output", o.output, "Folder for the records (one file per rank) and the summary CSV")->required();
  app.add_option("--threads", o.threads, "Threads per rank: 1 (start more ranks instead)")->capture_default_str();
  app.add_option("--shard", o.shard, "Run shard k of N: the points whose index is k-1 modulo N")->capture_default_str();
  app.add_flag("--resume", o.resume, "Complete the records already in --output, recomputing no finished point");
  int code = 0;
  try {
    app.parse(argc, argv);
    code = Run(o, rank, size);
  } catch (const CLI::ParseError& e) {
    code = rank == 0 ? app.exit(e) : e.get_exit_code();
    if (code != 0) code = 2;
  } catch (const std::invalid_argument& e) {  // the input: the same on every rank
    if (rank == 0) std::cerr << "galata-study-mpi: " << e.what() << "\n";
    code = 2;
  } catch (const std::exception& e) {
    std::cerr << "galata-study-mpi (rank " << rank << "): " << e.what() << "\n";
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  MPI_Finalize();
  return code;
}
