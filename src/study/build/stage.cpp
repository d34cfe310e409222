#include "study/build/stage.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/run_driver.hpp"
#include "io/yaml_reader.hpp"

namespace clod::study {
namespace fs = std::filesystem;

/// Wall seconds between the checkpoints of a cached stage (a full-size bed is hours on one core)
/// and of an experiment's own run (run_stage: a full-size EEPA cut is about 1 h); the test hook
/// CLOD_STAGE_CHECKPOINT_SECONDS sets another (test_stage_resume.py, test_sweep.py).
double stage_checkpoint_wall() {
  const char* e = std::getenv("CLOD_STAGE_CHECKPOINT_SECONDS");
  return e != nullptr ? std::strtod(e, nullptr) : 300.0;
}

YAML::Node num(double x) { return YAML::Node(fmt::format("{}", x)); }

YAML::Node vec(const Vec3& v) { return vec({v.x, v.y, v.z}); }

YAML::Node vec(std::initializer_list<double> values) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (double x : values) {
    n.push_back(num(x));
  }
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

void add_material(YAML::Node& root, const std::string& name, double density, double poisson,
                  double shear_modulus) {
  YAML::Node m = root["materials"][name];
  m["density"] = num(density);
  m["poisson"] = num(poisson);
  m["shear_modulus"] = num(shear_modulus);
}

YAML::Node interaction(const std::string& a, const std::string& b, double restitution,
                       double friction, double rolling_friction) {
  YAML::Node row;
  row["pair"] = YAML::Node(YAML::NodeType::Sequence);
  row["pair"].push_back(a);
  row["pair"].push_back(b);
  row["pair"].SetStyle(YAML::EmitterStyle::Flow);
  row["restitution"] = num(restitution);
  row["friction"] = num(friction);
  row["rolling_friction"] = num(rolling_friction);
  return row;
}

void add_material(YAML::Node& root, const MaterialValues& m) {
  add_material(root, m.name, m.density, m.poisson, m.shear_modulus);
}

YAML::Node interaction(const MaterialValues& a, const MaterialValues& b,
                       const InteractionValues& v) {
  return interaction(a.name, b.name, v.restitution, v.friction, v.rolling_friction);
}

std::string final_checkpoint(const StageResult& stage) {
  const std::vector<std::string> found = list_checkpoints(stage.dir);
  if (found.empty()) {
    throw std::runtime_error("the prepared state " + stage.dir + " has no checkpoint");
  }
  return found.front();
}

std::string relative_to(const std::string& target, const std::string& from) {
  return fs::relative(fs::absolute(target), fs::absolute(from)).string();
}

Resolved resolve_scenario(const YAML::Node& tree, const std::vector<std::string>& overrides,
                          const std::string& path) {
  YAML::Emitter emitter;
  emitter << tree;
  YamlDocument doc = YamlDocument::load_string(emitter.c_str(), path);
  for (const std::string& o : overrides) {
    doc.apply_override(o);
  }
  Resolved r;
  r.text = doc.resolved_text();
  // Exactly what `clod run PATH` will do with the file written from r.text.
  r.load = load_scenario_text(r.text, path);
  return r;
}

namespace {

void write_text(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) {
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  fs::rename(tmp, path);
}

void print_stage_start(const Resolved& r, const Simulation& sim, const StageOptions& o,
                       const std::string& dir) {
  for (const std::string& w : r.load.warnings) {
    std::fprintf(stderr, "clod: warning: %s: %s\n", o.label.c_str(), w.c_str());
  }
  for (const std::string& w : sim.warnings()) {
    std::fprintf(stderr, "clod: warning: %s: %s\n", o.label.c_str(), w.c_str());
  }
  std::fprintf(stderr, "clod experiment: %s: %zu bodies, dt %.4g s, %.4g s simulated -> %s\n",
               o.label.c_str(), sim.bodies().size(), sim.dt(), r.load.scenario.simulation.duration,
               dir.c_str());
}

/// Restores `sim` and `observers` from the newest valid checkpoint of `dir` (a stage a killed
/// process left). Returns its path, or empty when there is none. A checkpoint that this build
/// cannot continue (another build's fields, another scenario) stops the stage with one line: it
/// may be hours of work that the build that wrote it can resume, so it is never thrown away.
std::string resume_point(const std::string& dir, Simulation& sim, ObserverState& observers,
                         const StageOptions& o) {
  std::vector<std::string> skipped;
  std::string from = newest_valid_checkpoint(dir, skipped);
  if (from.empty()) {
    return {};
  }
  try {
    const CheckpointInfo h = read_checkpoint(from, sim, observers);
    if (!o.quiet) {
      std::fprintf(stderr, "clod experiment: %s: resumed from %s (t = %.6g s)\n", o.label.c_str(),
                   from.c_str(), h.time);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(
        fmt::format("{}: cannot resume from {} ({}); run the clod that wrote it, or remove {} "
                    "to make the stage again",
                    o.label, from, e.what(), dir));
  }
  return from;
}

/// Where a stage starts: from the beginning, or from the newest checkpoint in its folder, and
/// without one either in a folder cleared first (a cached stage's partial folder holds nothing
/// else) or in the folder as it is (an experiment's own folder: the sweep's case.json and log.txt,
/// the opener's STL).
enum class StartFrom { beginning, checkpoint_else_clear, checkpoint_else_beginning };

/// Runs the resolved scenario in `dir`, started as `start` says. A stage stopped by
/// SIGINT/SIGTERM throws RunInterrupted, its checkpoint written: nothing may be measured on half
/// a stage.
StageResult run_resolved(const std::string& dir, const Resolved& r, const StageOptions& o,
                         const Measure& measure, StartFrom start = StartFrom::beginning,
                         double checkpoint_wall_every = 0.0) {
  Simulation sim(r.load.scenario);
  ObserverState observers;
  const std::string from =
      start != StartFrom::beginning ? resume_point(dir, sim, observers, o) : std::string{};
  if (start == StartFrom::checkpoint_else_clear && from.empty()) {
    fs::remove_all(dir);  // a partial folder with nothing to resume from
  }
  fs::create_directories(dir);
  write_text((fs::path(dir) / "scenario.yaml").string(), r.text);
  if (!o.quiet) {
    print_stage_start(r, sim, o, dir);
  }
  RunOptions ro;
  ro.out_dir = dir;
  ro.quiet = o.quiet;
  ro.command_line = o.command_line;
  ro.on_step = o.watch;
  ro.resume = from.empty() ? nullptr : &observers;
  ro.restarted_from = from;
  ro.checkpoint_wall_every = checkpoint_wall_every;
  const RunReport rep = run_to_end(sim, ro);
  if (rep.signal != 0 || !rep.stopped_by.empty()) {
    throw RunInterrupted(
        fmt::format("{}: stopped at t = {:.6g} s; its checkpoint is in {} (the stage resumes "
                    "from it when run again)",
                    o.label, sim.time(), dir),
        rep.signal != 0 ? rep.signal : SIGINT);
  }
  StageResult s;
  s.dir = dir;
  s.digest = r.load.scenario.digest;
  s.wall_seconds = rep.wall_seconds;
  s.steps = rep.steps;
  if (measure) {
    s.measures = measure(sim);
  }
  return s;
}

/// An exclusive lock on a file, released when the object goes.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) {
      throw std::runtime_error("cannot lock " + path);
    }
  }
  ~FileLock() {
    if (fd_ >= 0) {
      ::flock(fd_, LOCK_UN);
      ::close(fd_);
    }
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

/// After a finished run: the checkpoints kept only for a resume go. What the scenario asked for
/// stays: its final checkpoint (the state a later stage starts from; the newest) or, with
/// output.checkpoint_every, its own (pruned to checkpoint_keep by the run).
void drop_wall_checkpoints(const std::string& dir, const OutputSpec& output) {
  if (output.checkpoint_every > 0.0) {
    return;
  }
  if (output.final_checkpoint) {
    prune_checkpoints(dir, 1);
    return;
  }
  fs::remove_all(fs::path(dir) / "checkpoints");
}

}  // namespace

StageResult run_stage(const std::string& dir, const YAML::Node& tree, const StageOptions& options,
                      const Measure& measure) {
  const Resolved r =
      resolve_scenario(tree, options.overrides, (fs::path(dir) / "scenario.yaml").string());
  if (options.watch) {
    // Watched step by step: the watcher's state is in no checkpoint, so no resume.
    return run_resolved(dir, r, options, measure);
  }
  // A checkpoint every stage_checkpoint_wall() s of wall time, and a start from the newest one
  // the folder holds: an experiment killed in its own run (a sweep's case when a session ends)
  // goes on where it stopped when run again into the same folder, to the same bits.
  StageResult s = run_resolved(dir, r, options, measure, StartFrom::checkpoint_else_beginning,
                               stage_checkpoint_wall());
  drop_wall_checkpoints(dir, r.load.scenario.output);
  return s;
}

namespace {

/// The finished stage in `dir`, if its stage.json says so for this digest.
std::optional<StageResult> finished_stage(const fs::path& dir, const std::string& digest) {
  std::ifstream in(dir / "stage.json");
  if (!in) {
    return std::nullopt;
  }
  const auto j = nlohmann::ordered_json::parse(in, nullptr, false);
  if (j.is_discarded() || j.value("status", "") != "finished" || j.value("digest", "") != digest) {
    return std::nullopt;
  }
  StageResult s;
  s.dir = dir.string();
  s.digest = digest;
  s.cached = true;
  s.wall_seconds = j.value("wall_seconds", 0.0);
  s.steps = j.value("steps", std::int64_t{0});
  s.measures = j.value("measures", nlohmann::ordered_json::object());
  return s;
}

/// Moves a killed process's folder (clod before resumable stages: NAME-DIGEST.tmpPID) to the
/// partial folder, so its checkpoints, if any, are not lost.
void adopt_old_partial(const fs::path& cache, const std::string& stem, const fs::path& partial) {
  for (const auto& e : fs::directory_iterator(cache)) {
    const std::string f = e.path().filename().string();
    if (e.is_directory() && f.rfind(stem + ".tmp", 0) == 0) {
      if (fs::exists(partial)) {
        fs::remove_all(e.path());
      } else {
        fs::rename(e.path(), partial);
      }
    }
  }
}

}  // namespace

StageResult cached_stage(const std::string& cache, const std::string& name, const YAML::Node& tree,
                         const StageOptions& options, const Measure& measure) {
  fs::create_directories(cache);
  // Every cached folder is a sibling, so a path "../other/final.csv" in the text means the same
  // file from the pending folder as from the final one.
  const fs::path pending = fs::path(cache) / (name + "-pending");
  const Resolved r =
      resolve_scenario(tree, options.overrides, (pending / "scenario.yaml").string());
  const std::string digest = r.load.scenario.digest;
  const std::string stem = name + "-" + digest;
  const fs::path dir = fs::path(cache) / stem;
  FileLock lock((fs::path(cache) / (stem + ".lock")).string());
  if (auto done = finished_stage(dir, digest)) {
    if (!options.quiet) {
      std::fprintf(stderr, "clod experiment: %s: reused %s\n", options.label.c_str(), dir.c_str());
    }
    return *done;
  }
  // Built in NAME-DIGEST.partial (renamed when finished, so a killed build never looks finished)
  // with a checkpoint every stage_checkpoint_wall() s of wall time: a killed build (a session that
  // ended, a sweep's job) resumes from its newest one, to the same bits.
  const fs::path partial = fs::path(cache) / (stem + ".partial");
  adopt_old_partial(cache, stem, partial);
  StageResult s = run_resolved(partial.string(), r, options, measure,
                               StartFrom::checkpoint_else_clear, stage_checkpoint_wall());
  prune_checkpoints(partial.string(), 1);  // the final one: what the experiments start from
  nlohmann::ordered_json j;
  j["status"] = "finished";
  j["stage"] = name;
  j["digest"] = digest;
  j["wall_seconds"] = s.wall_seconds;
  j["steps"] = s.steps;
  j["measures"] = s.measures;
  write_text((partial / "stage.json").string(), j.dump(2) + "\n");
  fs::remove_all(dir);
  fs::rename(partial, dir);
  s.dir = dir.string();
  return s;
}

}  // namespace clod::study
