#include "study/build/stage.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>

#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/run_driver.hpp"
#include "io/yaml_reader.hpp"

namespace clod::study {
namespace fs = std::filesystem;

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

StageResult run_resolved(const std::string& dir, const Resolved& r, const StageOptions& o,
                         const Measure& measure) {
  fs::create_directories(dir);
  write_text((fs::path(dir) / "scenario.yaml").string(), r.text);
  Simulation sim(r.load.scenario);
  if (!o.quiet) {
    for (const std::string& w : r.load.warnings) {
      std::fprintf(stderr, "clod: warning: %s: %s\n", o.label.c_str(), w.c_str());
    }
    for (const std::string& w : sim.warnings()) {
      std::fprintf(stderr, "clod: warning: %s: %s\n", o.label.c_str(), w.c_str());
    }
    std::fprintf(stderr, "clod experiment: %s: %zu bodies, dt %.4g s, %.4g s simulated -> %s\n",
                 o.label.c_str(), sim.bodies().size(), sim.dt(),
                 r.load.scenario.simulation.duration, dir.c_str());
  }
  RunOptions ro;
  ro.out_dir = dir;
  ro.quiet = o.quiet;
  ro.command_line = o.command_line;
  ro.on_step = o.watch;
  const RunReport rep = run_to_end(sim, ro);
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

}  // namespace

StageResult run_stage(const std::string& dir, const YAML::Node& tree, const StageOptions& options,
                      const Measure& measure) {
  const Resolved r =
      resolve_scenario(tree, options.overrides, (fs::path(dir) / "scenario.yaml").string());
  return run_resolved(dir, r, options, measure);
}

StageResult cached_stage(const std::string& cache, const std::string& name, const YAML::Node& tree,
                         const StageOptions& options, const Measure& measure) {
  fs::create_directories(cache);
  // Every cached folder is a sibling, so a path "../other/final.csv" in the text means the same
  // file from the pending folder as from the final one.
  const fs::path pending = fs::path(cache) / (name + "-pending");
  const Resolved r =
      resolve_scenario(tree, options.overrides, (pending / "scenario.yaml").string());
  const std::string digest = r.load.scenario.digest;
  const fs::path dir = fs::path(cache) / (name + "-" + digest);
  const fs::path marker = dir / "stage.json";
  FileLock lock((fs::path(cache) / (name + "-" + digest + ".lock")).string());
  if (fs::exists(marker)) {
    std::ifstream in(marker);
    const auto j = nlohmann::ordered_json::parse(in, nullptr, false);
    if (!j.is_discarded() && j.value("status", "") == "finished" &&
        j.value("digest", "") == digest) {
      StageResult s;
      s.dir = dir.string();
      s.digest = digest;
      s.cached = true;
      s.wall_seconds = j.value("wall_seconds", 0.0);
      s.steps = j.value("steps", std::int64_t{0});
      s.measures = j.value("measures", nlohmann::ordered_json::object());
      if (!options.quiet) {
        std::fprintf(stderr, "clod experiment: %s: reused %s\n", options.label.c_str(),
                     dir.c_str());
      }
      return s;
    }
  }
  const fs::path tmp = fs::path(cache) / fmt::format("{}-{}.tmp{}", name, digest, ::getpid());
  fs::remove_all(tmp);
  StageResult s = run_resolved(tmp.string(), r, options, measure);
  nlohmann::ordered_json j;
  j["status"] = "finished";
  j["stage"] = name;
  j["digest"] = digest;
  j["wall_seconds"] = s.wall_seconds;
  j["steps"] = s.steps;
  j["measures"] = s.measures;
  write_text((tmp / "stage.json").string(), j.dump(2) + "\n");
  fs::remove_all(dir);
  fs::rename(tmp, dir);
  s.dir = dir.string();
  return s;
}

}  // namespace clod::study
