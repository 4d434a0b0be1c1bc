#include "sim/study/suite_runner.h"

#include <fcntl.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include "scenes/input_error.h"
#include "scenes/scenario_loader.h"
#include "sim/engine/trial_runner.h"
#include "sim/output/output_dir.h"
#include "sim/output/output_path.h"
#include "sim/report/trial_outputs.h"
#include "sim/report/trial_report.h"
#include "sim/study/suite_report.h"
#include "sim/study/suite_results.h"
#include "sim/study/suite_trial_line.h"

namespace etasim {
namespace fs = std::filesystem;
namespace {

constexpr const char* kTrials = "trials.jsonl";
constexpr const char* kManifest = "suite.json";
// More trials than this on one machine is a study for a cluster (docs: --shard), refused up
// front rather than found out hours later.
constexpr size_t kMaxUnshardedTrials = 100000;

// "I/N" with 0 <= I < N <= 100000.
SuiteShard ParseShard(const std::string& index, const std::string& count, const std::string& what) {
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(s.c_str(), &end, 10);
    if (s.empty() || end != s.c_str() + s.size() || errno != 0 || v < 0 || v > 100000) return -1L;
    return v;
  };
  const long i = number(index), n = number(count);
  if (i < 0 || n < 1 || i >= n)
    ThrowInputError(
        what, 0, "",
        "'" + index + "/" + count + "' is not a shard (allowed: I/N with 0 <= I < N <= 100000)");
  return {int(i), int(n)};
}

std::string Env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

struct LoggedTrial {
  SuiteTrial trial;
  std::string line;
  std::string source;  // the file it came from, for messages
};

// The lines of DIR/trials.jsonl. A last line without its newline is a trial cut off by a kill:
// `repair` truncates the file before it (--resume), otherwise it is an error.
std::vector<LoggedTrial> ReadTrialLog(const fs::path& path, bool repair) {
  std::vector<LoggedTrial> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    ++line;
    if (end == std::string::npos) {
      if (!repair)
        ThrowInputError(
            path.string(), line, "",
            "the last trial is cut off (the run was killed: finish it with etasim suite --resume)");
      // The torn line goes: its trial runs again.
      if (::truncate(path.c_str(), off_t(start)) != 0)
        ThrowInputError(path.string(), line, "",
                        std::string("cannot drop the cut-off last trial: ") + std::strerror(errno));
      break;
    }
    const std::string l = text.substr(start, end - start);
    out.push_back({ParseSuiteTrial(l, path.string(), line), l, path.parent_path().string()});
    start = end + 1;
  }
  return out;
}

// Every (case, walker) of the manifest exactly once; InputError naming the first that is not.
void CheckComplete(const nlohmann::json& manifest, const std::vector<LoggedTrial>& trials,
                   const std::string& where) {
  std::map<std::pair<std::string, int>, std::string> seen;
  std::map<std::string, int> walkers;
  for (const auto& c : manifest.at("cases"))
    walkers[c.at("id").get<std::string>()] = c.at("walkers").get<int>();
  for (const auto& t : trials) {
    const auto it = walkers.find(t.trial.case_id);
    if (it == walkers.end() || t.trial.walker < 0 || t.trial.walker >= it->second)
      ThrowInputError(t.source, 0, "",
                      "trial '" + t.trial.case_id + "' walker " + std::to_string(t.trial.walker) +
                          " is not a trial of the suite");
    const auto [at, fresh] =
        seen.emplace(std::make_pair(t.trial.case_id, t.trial.walker), t.source);
    if (!fresh)
      ThrowInputError(where, 0, "",
                      "trial '" + t.trial.case_id + "' walker " + std::to_string(t.trial.walker) +
                          " is there twice (in '" + at->second + "' and '" + t.source + "')");
  }
  for (const auto& [id, n] : walkers)
    for (int w = 0; w < n; ++w)
      if (!seen.count({id, w}))
        ThrowInputError(where, 0, "",
                        "trial '" + id + "' walker " + std::to_string(w) + " is missing (" +
                            std::to_string(seen.size()) + " of " + manifest["trials"].dump() +
                            " trials present: a shard not run, not finished or not given)");
}

nlohmann::json WithoutShard(nlohmann::json m) {
  m.erase("shard");
  return m;
}

nlohmann::json ReadManifest(const fs::path& dir) {
  std::ifstream in(dir / kManifest, std::ios::binary);
  if (!in)
    ThrowInputError(dir.string(), 0, "",
                    "holds no suite.json (not the folder of an etasim suite run)");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    ThrowInputError((dir / kManifest).string(), 0, "", "is not a suite manifest");
  }
}

// The trial plan of a case of suite.json: its scenario, device, profile, cane, walkers, seed.
TrialPlan PlanOfCase(const nlohmann::json& c) {
  const std::string device = c.at("device").get<std::string>();
  const std::string profile = c.at("profile").get<std::string>();
  const std::string scenario = c.at("scenario").get<std::string>();
  TrialOverrides ov;
  if (device == "none")
    ov.no_device = true;
  else if (device != "scenario")
    ov.device = device;
  if (profile != "scenario") ov.profile = profile;
  ov.no_cane = c.value("no_cane", false);
  ov.walkers = c.at("walkers").get<int>();
  ov.seed = c.at("seed").get<uint64_t>();
  Scenario s = scenario == "default" ? DefaultScenario() : LoadScenario(scenario);
  return MakeTrialPlan(std::move(s), ov);
}

using Plans = std::map<int, std::unique_ptr<TrialPlan>>;

// A case's trial report (sim/report/trial_report.h) from its trial lines: the map, paths (the
// lines' one-second tracks), events, speeds and per-walker table; no sensor frames (not logged).
std::string CaseReport(const nlohmann::json& result, const TrialPlan& plan,
                       const std::string& suite, std::vector<TrialRecord> records) {
  ReportInput in;
  in.title = suite + ": " + result["id"].get<std::string>();
  in.scenario_name = plan.scenario.name;
  in.device_summary =
      plan.device_name == "none" ? "no device (" + plan.setup.profile.name + ")" : plan.device_name;
  // The case's summary as results.json has it (a merge's too: computed from the trial lines).
  in.summary = TrialSummary::FromJson(result["summary"], "results.json case " + in.title);
  in.results = result;
  in.scene = ReportSceneOf(plan.scenario, *plan.setup.scene);
  in.trials = std::move(records);
  if (plan.setup.device) in.actuators = ActuatorPictureOf(*plan.setup.encoding);
  return RenderTrialReport(in);
}

// Writes the results, prints what failed and returns the exit code. `write(name, text)` puts a
// file into the output folder atomically (creating its subfolder). `plans` holds the plans the
// run made; the rest (all of them for a merge) are made here for the case reports.
int Finish(const nlohmann::json& manifest, const std::vector<LoggedTrial>& logged,
           const nlohmann::json& timing,
           const std::function<void(const std::string&, const std::string&)>& write,
           const std::string& where, bool quiet, Plans& plans) {
  std::vector<SuiteTrial> trials;
  for (const auto& t : logged) trials.push_back(t.trial);
  SuiteResults r = ComputeSuiteResults(manifest, std::move(trials));
  r.results["timing"] = timing;  // the only block that varies between identical runs
  const std::string suite = manifest["suite"].get<std::string>();
  for (size_t i = 0; i < manifest["cases"].size(); ++i)
    if (!plans.count(int(i)))
      plans[int(i)] = std::make_unique<TrialPlan>(PlanOfCase(manifest["cases"][i]));
  try {
    write("results.json", r.results.dump(2) + "\n");
    write("junit.xml", r.junit);
    for (const auto& [name, bytes] : r.plots) write(name, bytes);
    for (size_t i = 0; i < manifest["cases"].size(); ++i) {
      const nlohmann::json& c = r.results["cases"][i];
      write(CaseReportPath(i, c["id"].get<std::string>()),
            CaseReport(c, *plans.at(int(i)), suite, std::move(r.case_records[i])));
    }
    // Last: a report.html is there only when every page it links to is.
    write("report.html", r.html);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    // A full disk or a folder made read-only: each file is whole or absent (WriteFileAtomic).
    ThrowInputError(where, 0, "", e.what());
  }
  const int cases = int(manifest["cases"].size()), failed = r.results["cases_failed"].get<int>();
  if (!quiet || failed > 0) {
    std::printf("suite %s: %d cases, %d passed, %d failed -> %s\n",
                manifest["suite"].get<std::string>().c_str(), cases, cases - failed, failed,
                where.c_str());
    if (failed > 0) {
      std::printf("%-44s %-36s %-28s %s\n", "failed case", "expect", "figure", "bound");
      for (const auto& f : r.failures) std::printf("%s\n", f.c_str());
    }
    std::fflush(stdout);
  }
  return r.pass ? 0 : 1;
}

// Appends whole lines and fsyncs each: a kill leaves at most the last line torn.
class TrialLog {
 public:
  explicit TrialLog(const fs::path& path) : path_(path.string()) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
      ThrowInputError(path_, 0, "", std::string("cannot write: ") + std::strerror(errno));
  }
  ~TrialLog() {
    if (fd_ >= 0) ::close(fd_);
  }
  TrialLog(const TrialLog&) = delete;
  TrialLog& operator=(const TrialLog&) = delete;
  void Append(std::string line) {
    line += '\n';
    std::lock_guard<std::mutex> lock(mutex_);
    size_t done = 0;
    while (done < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        ThrowInputError(path_, 0, "", std::string("cannot write: ") + std::strerror(errno));
      done += size_t(n);
    }
    if (::fsync(fd_) != 0)
      ThrowInputError(path_, 0, "", std::string("cannot write: ") + std::strerror(errno));
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

// The folder of a run: new, empty, or (with --resume) one with the same manifest.
void PrepareRunFolder(const fs::path& dir, const std::string& shown, const nlohmann::json& manifest,
                      bool resume) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) ThrowInputError("--out", 0, "", shown + " is not a folder");
    if (fs::exists(dir / kManifest, ec)) {
      if (!resume)
        ThrowInputError(
            "--out", 0, "",
            shown + " holds a suite run (allowed: --resume to finish it, or a new folder)");
      if (WithoutShard(ReadManifest(dir)) != WithoutShard(manifest) ||
          ReadManifest(dir)["shard"] != manifest["shard"])
        ThrowInputError("--out", 0, "",
                        shown +
                            " holds a run of another suite, suite version or shard (allowed: the "
                            "same suite and --shard)");
      return;
    }
    if (!fs::is_empty(dir, ec))
      ThrowInputError("--out", 0, "", shown + " is not empty and holds no suite run");
  }
  fs::create_directories(dir, ec);
  if (ec) ThrowInputError("--out", 0, "", "cannot create " + shown + ": " + ec.message());
  try {
    WriteFileAtomic((dir / kManifest).string(), manifest.dump(2) + "\n");
  } catch (const std::exception& e) {
    ThrowInputError("--out", 0, "", "cannot write into " + shown + ": " + e.what());
  }
}

}  // namespace

SuiteShard ResolveSuiteShard(const std::string& flag) {
  if (!flag.empty()) {
    const size_t slash = flag.find('/');
    if (slash == std::string::npos)
      ThrowInputError("--shard", 0, "",
                      "'" + flag + "' is not a shard (allowed: I/N with 0 <= I < N <= 100000)");
    return ParseShard(flag.substr(0, slash), flag.substr(slash + 1), "--shard");
  }
  if (const std::string id = Env("SLURM_ARRAY_TASK_ID"); !id.empty()) {
    const std::string n = Env("SLURM_ARRAY_TASK_COUNT");
    if (n.empty())
      ThrowInputError("SLURM_ARRAY_TASK_COUNT", 0, "", "is not set while SLURM_ARRAY_TASK_ID is");
    // Arrays given as 0-(N-1): the task ids are the shard indices (docs: sbatch --array=0-N).
    return ParseShard(id, n, "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
  }
  if (const std::string id = Env("JOB_COMPLETION_INDEX"); !id.empty()) {
    std::string n = Env("ETASIM_SHARD_COUNT");
    if (n.empty()) n = Env("JOB_COMPLETION_COUNT");
    if (n.empty())
      ThrowInputError("JOB_COMPLETION_INDEX", 0, "",
                      "is set but neither ETASIM_SHARD_COUNT nor JOB_COMPLETION_COUNT is");
    return ParseShard(id, n, "JOB_COMPLETION_INDEX/ETASIM_SHARD_COUNT");
  }
  return {};
}

int RunSuite(const SuiteSpec& spec, const SuiteRunOptions& o) {
  ValidateSuiteFigures(spec);
  if (o.shard.count == 1 && spec.trials() > kMaxUnshardedTrials)
    ThrowInputError(spec.file, 0, "",
                    std::to_string(spec.trials()) + " trials are more than " +
                        std::to_string(kMaxUnshardedTrials) +
                        " on one machine (allowed: split it with --shard I/N, docs/scale-out.md)");
  const nlohmann::json manifest = SuiteManifest(spec, o.shard.index, o.shard.count);
  // The shard's units in suite order: (case, walker).
  std::vector<std::pair<int, int>> units;
  size_t k = 0;
  for (size_t c = 0; c < spec.cases.size(); ++c)
    for (int w = 0; w < spec.cases[c].walkers; ++w, ++k)
      if (int(k % size_t(o.shard.count)) == o.shard.index) units.emplace_back(int(c), w);
  const fs::path dir = ResolveOutputPath(o.out, "--out");
  const std::string shown = DescribeOutputPath(o.out, dir);
  // Every plan first: a bad scenario, device or profile is refused before any folder or trial.
  Plans plans;
  for (const auto& [c, w] : units)
    if (!plans.count(c))
      plans[c] = std::make_unique<TrialPlan>(PlanOfCase(manifest["cases"][size_t(c)]));
  PrepareRunFolder(dir, shown, manifest, o.resume);
  std::vector<LoggedTrial> logged = ReadTrialLog(dir / kTrials, true);
  std::set<std::pair<std::string, int>> done;
  std::set<std::pair<int, int>> mine(units.begin(), units.end());
  for (const auto& t : logged) {
    int c = -1;
    for (size_t i = 0; i < spec.cases.size(); ++i)
      if (spec.cases[i].id == t.trial.case_id) c = int(i);
    if (!mine.count({c, t.trial.walker}))
      ThrowInputError((dir / kTrials).string(), 0, "",
                      "holds trial '" + t.trial.case_id + "' walker " +
                          std::to_string(t.trial.walker) + ", not one of this shard");
    if (!done.insert({t.trial.case_id, t.trial.walker}).second)
      ThrowInputError((dir / kTrials).string(), 0, "",
                      "holds trial '" + t.trial.case_id + "' walker " +
                          std::to_string(t.trial.walker) + " twice");
  }
  std::vector<std::pair<int, int>> pending;
  for (const auto& u : units)
    if (!done.count({spec.cases[size_t(u.first)].id, u.second})) pending.push_back(u);

  std::unique_ptr<tbb::global_control> threads;
  if (o.jobs > 0)
    threads =
        std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.jobs);
  const auto t0 = std::chrono::steady_clock::now();
  {
    TrialLog log(dir / kTrials);
    ProgressCounter progress(o.progress, pending.size());
    // As RunTrials (sim/engine/trial_runner.cpp): with as many trials as threads, each trial keeps
    // one thread, its frames in that core's cache.
    const bool one_thread_each = int(pending.size()) >= tbb::this_task_arena::max_concurrency();
    tbb::parallel_for(size_t(0), pending.size(), [&](size_t i) {
      const auto [c, w] = pending[i];
      const TrialPlan& plan = *plans.at(c);
      TrialSetup setup = plan.setup;
      setup.scenario = &plan.scenario;
      setup.snapshots = 0;
      TrialOutcome outcome;
      auto run = [&] {
        outcome = RunTrial(setup, w, SeedsOf(plan.seed, plan.scenario.sha256, plan.device_name, w));
      };
      if (one_thread_each) {
        tbb::task_arena single(1);
        single.execute(run);
      } else {
        run();
      }
      log.Append(SuiteTrialLine(spec.cases[size_t(c)].id, outcome, setup.device));
      progress.Advance();
    });
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json timing = {
      {"wall_s", std::round(wall * 1000) / 1000},
      {"trials_run", pending.size()},
      {"trials_per_s", wall > 0 ? std::round(double(pending.size()) / wall * 1000) / 1000 : 0.0}};
  if (o.shard.count > 1) {
    if (!o.quiet)
      std::fprintf(stderr,
                   "suite %s: shard %d/%d, %zu trials -> %s (etasim merge the shards' folders)\n",
                   spec.name.c_str(), o.shard.index, o.shard.count, units.size(), shown.c_str());
    return 0;
  }
  logged = ReadTrialLog(dir / kTrials, false);
  CheckComplete(manifest, logged, dir.string());
  return Finish(
      manifest, logged, timing,
      [&](const std::string& name, const std::string& text) {
        fs::create_directories((dir / name).parent_path());
        WriteFileAtomic((dir / name).string(), text);
      },
      dir.string(), o.quiet, plans);
}

int MergeSuiteShards(const std::vector<std::string>& dirs, const std::string& out, bool quiet) {
  std::optional<nlohmann::json> manifest;
  std::vector<LoggedTrial> logged;
  std::set<nlohmann::json> shards;
  for (const auto& d : dirs) {
    const fs::path dir = fs::weakly_canonical(fs::path(d));
    const nlohmann::json m = ReadManifest(dir);
    if (!manifest)
      manifest = WithoutShard(m);
    else if (WithoutShard(m) != *manifest)
      ThrowInputError(d, 0, "",
                      "is a run of another suite or suite version than '" + dirs.front() + "'");
    if (!shards.insert(m["shard"]).second)
      ThrowInputError(d, 0, "", "is shard " + m["shard"].dump() + " a second time");
    auto part = ReadTrialLog(dir / kTrials, false);
    for (auto& t : part) t.source = d;
    logged.insert(logged.end(), std::make_move_iterator(part.begin()),
                  std::make_move_iterator(part.end()));
  }
  (*manifest)["shard"] = {0, 1};
  CheckComplete(*manifest, logged, "merge");
  OutputDir dir(out);
  // The merged log in suite order: one file, as if one machine had run it.
  std::map<std::string, size_t> order;
  for (const auto& c : (*manifest)["cases"])
    order.emplace(c["id"].get<std::string>(), order.size());
  std::sort(logged.begin(), logged.end(), [&](const LoggedTrial& a, const LoggedTrial& b) {
    return std::make_pair(order.at(a.trial.case_id), a.trial.walker) <
           std::make_pair(order.at(b.trial.case_id), b.trial.walker);
  });
  std::string lines;
  for (const auto& t : logged) lines += t.line + "\n";
  WriteFileAtomic(dir.Path(kTrials), lines);
  WriteFileAtomic(dir.Path(kManifest), manifest->dump(2) + "\n");
  Plans plans;
  const int code = Finish(
      *manifest, logged, {{"merged_shards", dirs.size()}},
      [&](const std::string& name, const std::string& text) {
        fs::create_directories(fs::path(dir.Path(name)).parent_path());
        WriteFileAtomic(dir.Path(name), text);
      },
      dir.final_path(), quiet, plans);
  dir.Commit();
  return code;
}

}  // namespace etasim
