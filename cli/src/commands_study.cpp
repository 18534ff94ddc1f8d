// galata study run | merge | report: a design study swept through the point pipeline on every core,
// its records appended and flushed as points finish, resumable after any interruption.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <cstdint>
#include <iostream>
#include <memory>

#include "capabilities.hpp"
#include "galata/study/records.hpp"
#include "galata/study/report.hpp"
#include "galata/study/study.hpp"

namespace galata::cli {

namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};
extern "C" void OnStopSignal(int) { g_stop = true; }

std::string RecordFileName(const study::Shard& s) {
  return s.count == 1 ? "records.jsonl"
                      : "records-" + std::to_string(s.index + 1) + "-of-" + std::to_string(s.count) + ".jsonl";
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

void Progress(const study::RunSummary& r) {
  const long left = r.planned - r.skipped - r.done;
  const double rate = r.seconds > 0.0 ? r.done / r.seconds : 0.0;
  std::fprintf(stderr, "\r%ld/%ld points, %ld failed, %.0f points/s, %.0f s left   ", r.skipped + r.done, r.planned, r.failed, rate,
               rate > 0.0 ? left / rate : 0.0);
}

Command AttachStudy(CLI::App& parent) {
  auto* app = parent.add_subcommand("study", "Design studies: sweep an envelope through the point pipeline (run, merge, report)");
  auto* run = app->add_subcommand("run", "Run (or --resume) a study file's points into --output; records appended as points finish");
  auto study_path = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto threads = std::make_shared<int>(0);
  auto shard_text = std::make_shared<std::string>("1/1");
  auto resume = std::make_shared<bool>(false);
  run->add_option("--study", *study_path, "Study file (YAML)")->required();
  run->add_option("--output", *output, "Folder for the records (records*.jsonl), the summary CSV and the manifest")->required();
  run->add_option("--threads", *threads, "Worker threads (0: one per core)")->check(CLI::Range(0, 4096))->capture_default_str();
  run->add_option("--shard", *shard_text, "Run shard k of N: the points (under continuation, the lines) whose index is k-1 modulo N")
      ->capture_default_str();
  run->add_flag("--resume", *resume, "Complete the records already in --output, recomputing no finished point");
  auto* merge = app->add_subcommand("merge", "Merge the records of several runs or shards, sorted by point_id");
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto merged = std::make_shared<std::string>();
  merge->add_option("folders", *inputs, "Folders of records")->required();
  merge->add_option("--output", *merged, "Folder for the merged records.jsonl and summary.csv")->required();
  auto* report = app->add_subcommand("report", "Write a self-contained HTML page of a study folder: envelope maps and the failures");
  auto report_dir = std::make_shared<std::string>();
  auto report_out = std::make_shared<std::string>();
  report->add_option("folder", *report_dir, "Folder of records (a study run's --output, or a merge's)")->required();
  report->add_option("--output", *report_out, "The HTML file (default: FOLDER/report.html)");
  app->require_subcommand(1);
  return {app, [=](std::ostream& out) {
            if (report->parsed()) {
              const std::string html = report_out->empty() ? (fs::path(*report_dir) / "report.html").string() : *report_out;
              const study::ReportSummary r = study::WriteStudyReport(*report_dir, html);
              out << "report: " << html << " (" << r.points << " points, " << r.analysed << " analysed, " << r.failed
                  << " not analysed; " << r.maps.size() << " maps";
              for (std::size_t k = 0; k < r.axes.size(); ++k) out << (k == 0 ? " over " : " x ") << r.axes[k];
              out << ")\n";
              return kExitSuccess;
            }
            if (merge->parsed()) {
              std::vector<std::string> files;
              for (const std::string& f : *inputs)
                for (const std::string& file : study::RecordFilesIn(f)) files.push_back(file);
              const fs::path dir(*merged);
              for (const std::string& f : *inputs)
                if (fs::exists(dir) && fs::equivalent(fs::path(f), dir)) throw UsageError("--output: " + *merged + " is one of the inputs");
              fs::create_directories(dir);
              const long n = study::WriteSorted(files, (dir / "records.jsonl").string(), (dir / "summary.csv").string());
              out << "merged " << n << " points from " << inputs->size() << " folders into " << (dir / "records.jsonl").string() << "\n";
              return kExitSuccess;
            }
            const study::Study s = study::LoadStudyFile(*study_path);
            const study::Shard shard = study::ParseShard(*shard_text);
            const fs::path dir(*output);
            const fs::path records_path = dir / RecordFileName(shard), manifest_path = dir / "study.json";
            study::RunOptions options;
            options.threads = *threads;
            options.shard_index = shard.index;
            options.shard_count = shard.count;
            options.include_timing = !Globals().omit_timing;
            options.stop = &g_stop;
            if (fs::exists(records_path)) {
              if (!*resume)
                throw UsageError("--output: " + records_path.string() + " already holds records; --resume completes them, or give another folder");
              if (!study::IsManifestOf(manifest_path.string(), s))
                throw UsageError("--resume: the records in " + dir.string() + " are not of this study file and model (" +
                                 manifest_path.string() + " differs); give another --output");
              const study::RecordScan scan =
                  study::ScanRecordFile(records_path.string(), true, [](const nlohmann::json&, std::uint64_t, std::size_t) {});
              if (scan.discarded_partial_line) std::cerr << "galata study: discarded the half-written last line of " << records_path.string() << "\n";
              study::ResumeState state = study::ReadResumeState(s, {records_path.string()});
              options.finished = std::move(state.finished);
              options.recorded_trim = std::move(state.recorded_trim);
            } else {
              fs::create_directories(dir);
              WriteText(manifest_path, study::Manifest(s, *shard_text).dump(2) + "\n");
            }
            std::FILE* file = std::fopen(records_path.string().c_str(), "ab");
            if (file == nullptr) throw UsageError("--output: cannot append to " + records_path.string());
            const std::unique_ptr<std::FILE, int (*)(std::FILE*)> closer(file, &std::fclose);
            g_stop = false;
            std::signal(SIGINT, OnStopSignal);
            std::signal(SIGTERM, OnStopSignal);
            const bool terminal = ::isatty(STDERR_FILENO) == 1;
            const study::RunSummary r = study::RunStudy(
                s, options,
                [&](const nlohmann::json& record) {
                  const std::string line = study::RecordLine(record);
                  if (std::fwrite(line.data(), 1, line.size(), file) != line.size() || std::fflush(file) != 0)
                    throw std::runtime_error("cannot write " + records_path.string());
                },
                terminal ? std::function<void(const study::RunSummary&)>(Progress) : nullptr);
            std::signal(SIGINT, SIG_DFL);
            std::signal(SIGTERM, SIG_DFL);
            if (terminal) std::fprintf(stderr, "\n");
            const std::string summary_name = shard.count == 1 ? "summary.csv"
                                                              : "summary-" + std::to_string(shard.index + 1) + "-of-" + std::to_string(shard.count) + ".csv";
            (void)study::WriteSorted({records_path.string()}, "", (dir / summary_name).string());
            out << "study " << s.path << ": " << r.planned << " points in this shard, " << r.done << " run now, " << r.skipped
                << " already recorded, " << r.failed << " not analysed (each with its status and reason)";
            if (!Globals().omit_timing) out << ", " << Num(r.seconds, 3) << " s";
            out << "\nrecords: " << records_path.string() << "\n";
            if (r.interrupted)
              return ComputationFailed("study: interrupted after " + std::to_string(r.skipped + r.done) + " of " +
                                       std::to_string(r.planned) + " points; run again with --resume to complete it");
            return kExitSuccess;
          }};
}

}  // namespace

std::vector<Capability> StudyCapabilities() {
  return {{"study", "design studies: envelope sweeps through the point pipeline on every core, sharded, resumable",
           CapabilityState::kSelfConsistent, {}, AttachStudy}};
}

}  // namespace galata::cli
