#include "study/sweep/sweep.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <omp.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/error.hpp"
#include "io/provenance.hpp"
#include "io/results.hpp"
#include "study/sweep/sweep_estimate.hpp"
#include "study/sweep/sweep_plan.hpp"
#include "study/sweep/sweep_state.hpp"
#include "study/sweep/sweep_summary.hpp"

namespace clod::study {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::string last_line(const fs::path& log) {
  std::ifstream f(log);
  std::string line, last;
  while (std::getline(f, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) {
      last = line;
    }
  }
  return last;
}

// ---- the child process -----------------------------------------------------------------------

std::vector<std::string> child_args(const SweepCase& c, const std::string& dir,
                                    const std::string& cache, int threads) {
  const ExperimentOptions& o = c.options;
  std::vector<std::string> a{"clod", "experiment", o.name};
  if (uses_disk(o.name)) {
    if (!o.disk.stl.empty()) {
      a.insert(a.end(), {"--opener", o.disk.stl});
    } else {
      a.insert(a.end(), {"--profile", o.disk.profile, "--magnification",
                         fmt::format("{:.17g}", o.disk.magnification)});
    }
  }
  if (experiment_traits(o.name).takes_speed) {
    a.insert(a.end(), {"--speed", fmt::format("{:.17g}", o.speed_kmh)});
  }
  a.insert(a.end(), {"--replicate", std::to_string(o.replicate), "--out", case_dir(dir, c).string(),
                     "--cache", cache, "--threads", std::to_string(threads), "--quiet"});
  if (!o.sets.empty()) {
    a.emplace_back("--set");  // one --set with every value: the option takes them all
    a.insert(a.end(), o.sets.begin(), o.sets.end());
  }
  return a;
}

/// Starts `clod experiment` for the case with its output in the case's log.txt. The child gets
/// SIGTERM when the sweep dies (PR_SET_PDEATHSIG), so a killed sweep leaves no orphan holding a
/// case, and the run that was going (a bed or tube being built, or the case's own) writes its
/// checkpoint first (it resumes from it). `append`: a resumed case keeps its earlier log.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log, std::string exe,
            bool append) {
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& s : args) {
    argv.push_back(const_cast<char*>(s.c_str()));
  }
  argv.push_back(nullptr);
  if (exe.empty()) {
    exe = fs::read_symlink("/proc/self/exe").string();
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    throw std::runtime_error("fork failed");
  }
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) {
      ::_exit(127);
    }
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | (append ? O_APPEND : O_TRUNC), 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

/// Whether a case's folder is kept for its experiment to go on from the checkpoint its stopped
/// run left (study/build/stage.cpp, run_stage): the same case (digest), stopped from outside (the
/// sweep gone while it ran, or the case killed by a signal: SIGTERM exits 143, SIGINT 130), and a
/// checkpoint there. A case that failed by itself starts again from nothing. Read with the case's
/// lock held: a case.json that still says "running" is then a run that stopped.
bool resumable(const CaseState& before, const fs::path& folder) {
  const bool stopped = before.status == CaseStatus::running ||
                       before.status == CaseStatus::interrupted ||
                       (before.status == CaseStatus::failed &&
                        (before.exit_code == -1 || before.exit_code == 128 + SIGTERM ||
                         before.exit_code == 128 + SIGINT));
  if (!stopped) {
    return false;
  }
  std::error_code ec;  // (an experiment of several runs has a folder for each: the shear box)
  for (const auto& e : fs::recursive_directory_iterator(folder, ec)) {
    if (e.path().extension() == ".clod" && e.path().parent_path().filename() == "checkpoints") {
      return true;
    }
  }
  return false;
}

// ---- the runner ------------------------------------------------------------------------------

struct Running {
  std::size_t index = 0;  ///< into the plan
  int lock = -1;
  double started = 0.0;
};

class Runner {
 public:
  /// `base_done`: this process's cases that had finished before it started.
  Runner(const SweepOptions& o, const SweepPlan& plan, std::string dir, std::size_t base_done)
      : o_(o), plan_(plan), dir_(std::move(dir)), base_done_(base_done), done_(base_done) {}
  void run(std::vector<std::size_t> todo, int jobs, int threads);
  int failed() const { return failed_; }

 private:
  bool start(std::size_t index, int threads);
  void finish(pid_t pid, int status);
  void progress(bool force);
  double eta() const;

  const SweepOptions& o_;
  const SweepPlan& plan_;
  std::string dir_;
  std::map<pid_t, Running> running_;
  std::map<std::string, std::vector<double>> walls_;  ///< per experiment, finished cases
  std::vector<std::size_t> todo_;  ///< plan indices of this process's unfinished cases
  std::size_t pending_from_ = 0;   ///< todo_[pending_from_...] have not started
  std::size_t base_done_ = 0, done_ = 0, skipped_ = 0;
  int failed_ = 0;
  int jobs_ = 1;
  double last_print_ = 0.0;
};

bool Runner::start(std::size_t index, int threads) {
  const SweepCase& c = plan_.cases[index];
  const int lock = try_lock(lock_path(dir_, c));
  if (lock < 0) {
    ++skipped_;  // another process runs it
    return false;
  }
  const CaseState before = read_state(dir_, c);
  if (before.status == CaseStatus::finished) {
    ::close(lock);  // finished by another process since we looked
    ++done_;
    return false;
  }
  const fs::path folder = case_dir(dir_, c);
  const bool resume = resumable(before, folder);
  if (!resume) {
    fs::remove_all(folder);
  }
  fs::create_directories(folder);
  const std::string cache = o_.cache.empty() ? (fs::path(dir_) / "cache").string() : o_.cache;
  const std::vector<std::string> args = child_args(c, dir_, cache, threads);
  std::string command;
  for (const std::string& a : args) {
    command += (command.empty() ? "" : " ") + a;
  }
  Json j;
  j["case"] = c.name;
  j["status"] = "running";
  j["digest"] = c.digest;
  j["attempt"] = before.attempt + 1;
  j["host"] = host_name();
  j["started"] = utc_now();
  j["command"] = command;
  if (resume) {
    j["resumed"] =
        true;  // from the checkpoint its stopped run left (experiment/run.json say which)
  }
  write_json_file(folder / "case.json", j);
  const pid_t pid = spawn(args, folder / "log.txt", o_.executable, resume);
  running_[pid] = Running{index, lock, omp_get_wtime()};
  return true;
}

void Runner::finish(pid_t pid, int status) {
  const Running r = running_.at(pid);
  running_.erase(pid);
  const SweepCase& c = plan_.cases[r.index];
  const fs::path folder = case_dir(dir_, c);
  Json j = read_json(folder / "case.json").value_or(Json::object());
  const double wall = omp_get_wtime() - r.started;
  j["wall_seconds"] = wall;
  j["finished"] = utc_now();
  const bool ok =
      WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::exists(folder / "experiment.json");
  if (ok) {
    j["status"] = "finished";
    j["exit_code"] = 0;
    walls_[c.options.name].push_back(wall);
    ++done_;
  } else {
    const std::string line = last_line(folder / "log.txt");
    j["status"] = "failed";
    j["exit_code"] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    j["reason"] = WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                                      : (line.empty() ? "no output" : line);
    ++failed_;
    if (!o_.quiet) {
      std::fprintf(stderr, "sweep: %s failed: %s\n", c.name.c_str(),
                   j["reason"].get<std::string>().c_str());
    }
  }
  write_json_file(folder / "case.json", j);
  ::close(r.lock);
}

double Runner::eta() const {
  double all = 0.0;
  std::size_t n = 0;
  for (const auto& [name, w] : walls_) {
    for (const double x : w) {
      all += x;
      ++n;
    }
  }
  if (n == 0) {
    return -1.0;
  }
  auto mean_of = [&](const std::string& e) {
    const auto it = walls_.find(e);
    if (it == walls_.end() || it->second.empty()) {
      return all / static_cast<double>(n);
    }
    double s = 0.0;
    for (const double x : it->second) {
      s += x;
    }
    return s / static_cast<double>(it->second.size());
  };
  double left = 0.0;
  for (const auto& [pid, r] : running_) {
    left +=
        std::max(0.0, mean_of(plan_.cases[r.index].options.name) - (omp_get_wtime() - r.started));
  }
  for (std::size_t k = pending_from_; k < todo_.size(); ++k) {
    left += mean_of(plan_.cases[todo_[k]].options.name);
  }
  return left / std::max(1, jobs_);
}

void Runner::progress(bool force) {
  const double now = omp_get_wtime();
  if (o_.quiet || (!force && now - last_print_ < 10.0)) {
    return;
  }
  last_print_ = now;
  std::string names;
  for (const auto& [pid, r] : running_) {
    names += fmt::format("{}{} {}", names.empty() ? "" : ", ", plan_.cases[r.index].name,
                         duration_text(now - r.started));
  }
  std::fprintf(stderr, "sweep: %zu/%zu done, %d failed, %zu running%s%s%s, ETA %s\n", done_,
               todo_.size() + base_done_, failed_, running_.size(), names.empty() ? "" : " (",
               names.c_str(), names.empty() ? "" : ")", duration_text(eta()).c_str());
}

void Runner::run(std::vector<std::size_t> todo, int jobs, int threads) {
  todo_ = std::move(todo);
  jobs_ = jobs;
  while (pending_from_ < todo_.size() || !running_.empty()) {
    while (static_cast<int>(running_.size()) < jobs && pending_from_ < todo_.size()) {
      if (start(todo_[pending_from_++], threads)) {
        progress(true);
      }
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running_.count(pid) != 0) {
      finish(pid, status);
      progress(true);
      continue;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    progress(false);
  }
}

// ---- the commands ----------------------------------------------------------------------------

std::string sweep_folder(const SweepOptions& o, const SweepPlan& plan) {
  return o.out.empty() ? (fs::path("results") / ("sweep-" + plan.name)).string() : o.out;
}

Json plan_json(const SweepPlan& plan, const SweepOptions& o) {
  Json j;
  j["study"] = fs::absolute(plan.file).lexically_normal().string();
  j["name"] = plan.name;
  j["digest"] = plan.digest;
  add_provenance(j, o.command_line);
  j["cases"] = Json::array();
  for (const SweepCase& c : plan.cases) {
    j["cases"].push_back({{"name", c.name},
                          {"experiment", c.options.name},
                          {"design", c.design},
                          {"speed_kmh", c.options.speed_kmh},
                          {"replicate", c.options.replicate},
                          {"sets", c.options.sets},
                          {"digest", c.digest}});
  }
  return j;
}

Json provenance(const SweepPlan& plan, const std::vector<CaseState>& states, int jobs,
                int threads) {
  double wall = 0.0;
  for (const CaseState& s : states) {
    wall += s.status == CaseStatus::finished ? s.wall_seconds : 0.0;
  }
  Json j;
  add_version(j);
  j["study"] = fs::absolute(plan.file).lexically_normal().string();
  j["plan_digest"] = plan.digest;
  j["machine"] = machine_description();
  j["jobs"] = jobs;
  j["threads"] = threads;
  j["wall_seconds_total"] = wall;
  j["created"] = utc_now();
  return j;
}

/// Aggregates what the folder holds; the lock makes the last shard to finish the last writer.
SweepSummary aggregate(const std::string& dir, const SweepPlan& plan, int jobs, int threads) {
  const int fd =
      ::open((fs::path(dir) / "aggregate.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd >= 0) {
    ::flock(fd, LOCK_EX);
  }
  const std::vector<CaseState> states = read_states(dir, plan);
  SweepSummary s = summarize(plan, states);
  write_summary(dir, plan, states, s, provenance(plan, states, jobs, threads));
  if (fd >= 0) {
    ::close(fd);
  }
  return s;
}

/// What a case's cost is measured by: its experiment and speed.
int default_jobs() {
  // Measured on the 2-core development machine with examples/study/quick.yaml (docs/sweep.md):
  // one case on both cores (125.9 s, median of 2) finished a little sooner than two cases side by
  // side on one core each (129.1 s), as two cases wait on one prepared bed or tube at the start.
  return 1;
}

}  // namespace

int run_sweep(const SweepOptions& o) {
  if (o.shard_n < 1 || o.shard_k < 0 || o.shard_k >= o.shard_n) {
    throw InputError(SourceLocation{"command line", 0, 0}, "--shard",
                     fmt::format("expected K/N with 0 <= K < N, got {}/{}", o.shard_k, o.shard_n));
  }
  if (o.jobs < 0 || o.threads < 0) {
    throw InputError(SourceLocation{"command line", 0, 0}, o.jobs < 0 ? "--jobs" : "--threads",
                     "must be >= 1");
  }
  return run_plan(load_sweep_plan(o.study), o);
}

int run_plan(const SweepPlan& plan, const SweepOptions& o) {
  const std::string dir = sweep_folder(o, plan);
  const int jobs = o.jobs > 0 ? o.jobs : default_jobs();
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int threads = o.threads > 0 ? o.threads : std::max(1, cores / jobs);
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard_n)) == o.shard_k) {
      mine.push_back(i);
    }
  }
  if (o.dry_run) {
    return dry_run(plan, mine, dir, jobs);
  }
  fs::create_directories(fs::path(dir) / "cases");
  rename_legacy_cases(dir, plan);
  write_json_file(fs::path(dir) / "sweep.json", plan_json(plan, o));
  int failed = 0;
  if (!o.aggregate_only) {
    std::vector<std::size_t> todo;
    std::size_t done = 0;
    for (const std::size_t i : mine) {
      if (read_state(dir, plan.cases[i]).status == CaseStatus::finished) {
        ++done;
      } else {
        todo.push_back(i);
      }
    }
    Runner runner(o, plan, dir, done);
    runner.run(todo, jobs, threads);
    failed = runner.failed();
  }
  const SweepSummary s = aggregate(dir, plan, jobs, threads);
  if (!o.quiet) {
    std::fprintf(stderr, "sweep: %zu of %zu cases finished%s, %zu failed; %s\n", s.finished,
                 s.total, s.complete() ? "" : " (the summary is marked incomplete)",
                 s.failed.size(), (fs::path(dir) / "summary.csv").string().c_str());
  }
  return failed > 0 ? 1 : 0;
}

}  // namespace clod::study
