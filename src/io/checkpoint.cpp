#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "clod/version.hpp"
#include "core/error.hpp"
#include "io/yaml_reader.hpp"

namespace clod {
namespace fs = std::filesystem;
namespace {

constexpr char kMagic[8] = {'C', 'L', 'O', 'D', 'C', 'K', 'P', 'T'};
constexpr std::size_t kFixed = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
constexpr std::size_t kChecksum = 16;

template <typename A>
void visit_header(A& a, CheckpointInfo& h) {
  std::vector<std::string> text{h.clod_version, h.scenario_digest};
  a.strings("header.text", text);
  a.scalar("header.step", h.step);
  a.scalar("header.time", h.time);
  if constexpr (A::kReading) {
    if (text.size() != 2) {
      throw StateMismatch("the header has no version and digest");
    }
    h.clod_version = text[0];
    h.scenario_digest = text[1];
  }
}

template <typename A>
void visit_names(A& a, CheckpointNames& n) {
  a.strings("names.templates", n.templates);
  a.strings("names.materials", n.materials);
  a.strings("names.geometries", n.geometries);
  a.field("names.primitive_geometry", n.primitive_geometry);
  a.field("names.mesh_geometry", n.mesh_geometry);
}

CheckpointNames names_of(const Simulation& sim) {
  CheckpointNames n;
  const Scenario& sc = sim.scenario();
  for (const TemplateSpec& t : sc.templates) {
    n.templates.push_back(t.name);
  }
  for (const MaterialSpec& m : sc.materials) {
    n.materials.push_back(m.name);
  }
  for (const GeometrySpec& g : sc.geometries) {
    n.geometries.push_back(g.name);
  }
  for (const Primitive& p : sim.primitives()) {
    n.primitive_geometry.push_back(p.geometry);
  }
  for (const MeshWall& m : sim.meshes()) {
    n.mesh_geometry.push_back(m.geometry);
  }
  return n;
}

template <typename A>
void visit_observers(A& a, ObserverState& o) {
  a.scalar("output.timeseries_bytes", o.timeseries_bytes);
  a.scalar("output.vtk_index", o.vtk_index);
  std::vector<std::int64_t> counts;
  std::vector<double> times;
  std::vector<std::string> files;
  for (const auto& s : o.series) {
    counts.push_back(static_cast<std::int64_t>(s.size()));
    for (const auto& [t, f] : s) {
      times.push_back(t);
      files.push_back(f);
    }
  }
  a.field("output.series_frames", counts);
  a.field("output.frame_times", times);
  a.strings("output.frame_files", files);
  a.optional_field("output.quiet_watch", o.quiet, 0);  // absent before the quiet stop existed
  if constexpr (A::kReading) {
    if (times.size() != files.size()) {
      throw StateMismatch("the VTK frames' times and files differ in number");
    }
    o.series.assign(counts.size(), {});
    std::size_t k = 0;
    for (std::size_t s = 0; s < counts.size(); ++s) {
      for (std::int64_t n = 0; n < counts[s]; ++n, ++k) {
        if (k >= times.size()) {
          throw StateMismatch("more VTK frames counted than stored");
        }
        o.series[s].emplace_back(times[k], files[k]);
      }
    }
  }
}

/// The test hook of docs/checkpoints.md: CLOD_CRASH_IN_CHECKPOINT=K kills the process (SIGKILL)
/// halfway through writing its K-th checkpoint, the way a power cut or the OOM killer would.
bool crash_now() {
  static int written = 0;
  static const int at = [] {
    const char* e = std::getenv("CLOD_CRASH_IN_CHECKPOINT");
    return e ? std::atoi(e) : 0;
  }();
  return at > 0 && ++written == at;
}

void write_all(int fd, const char* p, std::size_t n, const std::string& path) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      ::close(fd);
      throw std::runtime_error(fmt::format("cannot write {}", path));
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

std::int64_t step_of(const fs::path& p) {
  const std::string name = p.filename().string();
  constexpr std::string_view prefix = "checkpoint_";
  if (name.rfind(prefix, 0) != 0 || p.extension() != ".clod") {
    return -1;
  }
  const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - 5);
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) {
    return -1;
  }
  return std::stoll(digits);
}

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw InputError(SourceLocation{path, 0, 0}, "", "not a checkpoint that fits: " + why);
}

}  // namespace

/// The file's payload after every check that needs no simulation (magic, format, checksum).
std::string checkpoint_payload(const std::string& path, std::uint32_t& format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    refuse(path, "cannot be read");
  }
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string bytes = buf.str();
  if (bytes.size() < kFixed + kChecksum ||
      bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0) {
    refuse(path, "no clod checkpoint header");
  }
  std::uint64_t length = 0;
  std::memcpy(&format, bytes.data() + sizeof kMagic, sizeof format);
  std::memcpy(&length, bytes.data() + sizeof kMagic + sizeof format, sizeof length);
  if (format < kCheckpointFormatOldest || format > kCheckpointFormat) {
    refuse(path, fmt::format("format version {}, this clod reads {} to {}", format,
                             kCheckpointFormatOldest, kCheckpointFormat));
  }
  if (length != bytes.size() - kFixed - kChecksum) {
    refuse(path, "truncated or padded (its length does not match its header)");
  }
  const std::string sum = bytes.substr(bytes.size() - kChecksum);
  if (fnv1a_hex(bytes.substr(0, bytes.size() - kChecksum)) != sum) {
    refuse(path, "its checksum does not match (the file is damaged)");
  }
  return bytes.substr(kFixed, length);
}

CheckpointInfo read_checkpoint_header(StateReader& r, std::uint32_t format,
                                      CheckpointNames& names) {
  CheckpointInfo h;
  h.format = format;
  visit_header(r, h);
  if (format >= 3) {
    visit_names(r, names);
  }
  return h;
}

std::string checkpoint_path(const std::string& results_dir, std::int64_t step) {
  return fmt::format("{}/checkpoints/checkpoint_{:06d}.clod", results_dir, step);
}

std::uint64_t write_checkpoint(const std::string& path, const Simulation& sim,
                               const ObserverState& observers) {
  StateWriter w;
  CheckpointInfo h;
  h.clod_version = kVersion;
  h.scenario_digest = sim.scenario().state_digest;
  h.step = sim.step_count();
  h.time = sim.time();
  visit_header(w, h);
  CheckpointNames names = names_of(sim);
  visit_names(w, names);
  sim.save_state(w);
  ObserverState o = observers;
  visit_observers(w, o);

  std::string file(kMagic, sizeof kMagic);
  const std::uint32_t format = kCheckpointFormat;
  const std::uint64_t length = w.bytes().size();
  file.append(reinterpret_cast<const char*>(&format), sizeof format);
  file.append(reinterpret_cast<const char*>(&length), sizeof length);
  file += w.bytes();
  file += fnv1a_hex(file);

  fs::create_directories(fs::path(path).parent_path());
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error(fmt::format("cannot write {}", tmp));
  }
  if (crash_now()) {
    write_all(fd, file.data(), file.size() / 2, tmp);
    ::kill(::getpid(), SIGKILL);
  }
  write_all(fd, file.data(), file.size(), tmp);
  ::fsync(fd);
  ::close(fd);
  fs::rename(tmp, path);
  return file.size();
}

CheckpointInfo read_checkpoint(const std::string& path, Simulation& sim, ObserverState& observers) {
  std::uint32_t format = 0;
  const std::string payload = checkpoint_payload(path, format);
  CheckpointInfo h;
  try {
    StateReader r(payload);
    CheckpointNames names;
    h = read_checkpoint_header(r, format, names);
    h.path = path;
    h.bytes = payload.size() + kFixed + kChecksum;
    if (h.scenario_digest != sim.scenario().state_digest) {
      refuse(path, fmt::format("it was written for another scenario (state digest {}, this "
                               "scenario's {})",
                               h.scenario_digest, sim.scenario().state_digest));
    }
    sim.restore_state(r);
    visit_observers(r, observers);
    r.expect_end();
  } catch (const StateMismatch& e) {
    refuse(path, e.what());
  }
  return h;
}

std::vector<std::string> list_checkpoints(const std::string& results_dir) {
  std::vector<std::pair<std::int64_t, std::string>> found;
  const fs::path dir = fs::path(results_dir) / "checkpoints";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    return {};
  }
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::int64_t s = step_of(e.path());
    if (s >= 0 && e.is_regular_file()) {
      found.emplace_back(s, e.path().string());
    }
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a > b; });
  std::vector<std::string> out;
  for (auto& [s, p] : found) {
    out.push_back(std::move(p));
  }
  return out;
}

std::string newest_valid_checkpoint(const std::string& results_dir,
                                    std::vector<std::string>& skipped) {
  for (const std::string& p : list_checkpoints(results_dir)) {
    try {
      std::uint32_t format = 0;
      (void)checkpoint_payload(p, format);
      return p;
    } catch (const InputError& e) {
      skipped.push_back(e.what());
    }
  }
  return {};
}

void prune_checkpoints(const std::string& results_dir, int keep) {
  const std::vector<std::string> all = list_checkpoints(results_dir);
  for (std::size_t k = static_cast<std::size_t>(std::max(keep, 1)); k < all.size(); ++k) {
    std::error_code ec;
    fs::remove(all[k], ec);
  }
}

}  // namespace clod
