#include "io/results.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/provenance.hpp"

namespace clod {
namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::size_t peak_memory_bytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) {
    return 0;
  }
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports kilobytes
}

ResultsWriter::ResultsWriter(std::string directory, const Simulation& sim, const RunInfo& info,
                             const ObserverState* resume)
    : dir_(std::move(directory)) {
  fs::create_directories(dir_);
  if (!resume) {
    // What an earlier run left here would pass for this run's results.
    for (const char* f : {"final.csv", "bonds.csv", "summary.json"}) {
      fs::remove(fs::path(dir_) / f);
    }
    fs::remove_all(fs::path(dir_) / "checkpoints");
  }
  write_run_json(sim, info);
  open_timeseries(sim, resume);
  if (sim.scenario().output.vtk_every > 0.0) {
    const std::string vtk = dir_ + "/vtk";
    // Frames of an earlier run in the same folder would mix into the series: remove them.
    if (fs::exists(vtk) && !resume) {
      for (const auto& e : fs::directory_iterator(vtk)) {
        const auto ext = e.path().extension();
        if (ext == ".vtu" || ext == ".pvd") {
          fs::remove(e.path());
        }
      }
    }
    fs::create_directories(vtk);
    particle_series_ = std::make_unique<VtkSeries>(vtk, "particles");
    if (sim.bond_table().any()) {
      bond_series_ = std::make_unique<VtkSeries>(vtk, "bonds");
    }
    body_series_ = std::make_unique<VtkSeries>(vtk, "bodies");
    for (const GeometrySpec& g : sim.scenario().geometries) {
      if (!g.is_virtual) {
        geometry_series_.emplace_back(vtk, g.name);
      }
    }
    if (resume) {
      vtk_index_ = resume->vtk_index;
      std::size_t k = 0;
      for (VtkSeries* series : all_series()) {
        if (k < resume->series.size()) {
          series->set_frames(resume->series[k]);
        }
        ++k;
      }
    }
  }
}

std::vector<VtkSeries*> ResultsWriter::all_series() {
  std::vector<VtkSeries*> out;
  for (VtkSeries* s : {particle_series_.get(), bond_series_.get(), body_series_.get()}) {
    if (s) {
      out.push_back(s);
    }
  }
  for (VtkSeries& s : geometry_series_) {
    out.push_back(&s);
  }
  return out;
}

void ResultsWriter::open_timeseries(const Simulation& sim, const ObserverState* resume) {
  const std::string path = dir_ + "/timeseries.csv";
  std::error_code ec;
  if (resume && fs::file_size(path, ec) >= resume->timeseries_bytes && !ec) {
    // The rows up to the checkpoint are the saved run's; later ones are written again.
    fs::resize_file(path, resume->timeseries_bytes);
    timeseries_ = std::fopen(path.c_str(), "ab");
    if (!timeseries_) {
      throw std::runtime_error(fmt::format("cannot write {}", path));
    }
    return;
  }
  timeseries_ = std::fopen(path.c_str(), "wb");
  if (!timeseries_) {
    throw std::runtime_error(fmt::format("cannot write {}", path));
  }
  std::string header =
      "time,bodies,spheres,contacts,kinetic_energy,max_overlap,bonds_formed,bonds_intact,"
      "bonds_broken";
  for (const GeometrySpec& g : sim.scenario().geometries) {
    for (const char* c : {"fx", "fy", "fz", "f", "tx", "ty", "tz"}) {
      header += fmt::format(",{}.{}", g.name, c);
    }
  }
  header += ",elastic_energy,max_normal_force,step_ratio\n";
  std::fputs(header.c_str(), timeseries_);
}

ObserverState ResultsWriter::observer_state() {
  ObserverState o;
  if (timeseries_) {
    std::fflush(timeseries_);
    o.timeseries_bytes = static_cast<std::uint64_t>(std::ftell(timeseries_));
  }
  o.vtk_index = vtk_index_;
  for (VtkSeries* s : all_series()) {
    o.series.push_back(s->frames());
  }
  return o;
}

ResultsWriter::~ResultsWriter() {
  if (timeseries_) {
    std::fclose(timeseries_);
  }
}

void ResultsWriter::sample(const Simulation& sim) {
  const BondCounts bonds = sim.bond_counts();
  std::string row =
      fmt::format("{:.9g},{},{},{},{:.9g},{:.9g},{},{},{}", sim.time(), sim.bodies().size(),
                  sim.spheres().size(), sim.contact_count(), sim.kinetic_energy(),
                  sim.max_overlap(), bonds.formed, bonds.intact, bonds.broken());
  for (const GeometryLoad& l : sim.loads()) {
    row += fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}", l.force.x, l.force.y,
                       l.force.z, norm(l.force), l.torque.x, l.torque.y, l.torque.z);
  }
  row += fmt::format(",{:.9g},{:.9g},{:.4g}\n", sim.elastic_energy(), sim.max_normal_force(),
                     sim.step_ratio());
  std::fputs(row.c_str(), timeseries_);
}

void ResultsWriter::vtk_frame(const Simulation& sim) {
  if (!particle_series_) {
    return;
  }
  const std::string file = fmt::format("particles_{:06d}.vtu", vtk_index_);
  write_particles_vtu(dir_ + "/vtk/" + file, sim);
  particle_series_->add(sim.time(), file);
  if (bond_series_) {
    const std::string bond_file = fmt::format("bonds_{:06d}.vtu", vtk_index_);
    write_bonds_vtu(dir_ + "/vtk/" + bond_file, sim);
    bond_series_->add(sim.time(), bond_file);
  }
  const std::string bfile = fmt::format("bodies_{:06d}.vtu", vtk_index_);
  write_bodies_vtu(dir_ + "/vtk/" + bfile, sim);
  body_series_->add(sim.time(), bfile);
  std::size_t k = 0;
  for (std::size_t g = 0; g < sim.scenario().geometries.size(); ++g) {
    const GeometrySpec& spec = sim.scenario().geometries[g];
    if (spec.is_virtual) {
      continue;
    }
    const std::string gfile = fmt::format("{}_{:06d}.vtu", spec.name, vtk_index_);
    write_geometry_vtu(dir_ + "/vtk/" + gfile, sim, static_cast<int>(g));
    geometry_series_[k++].add(sim.time(), gfile);
  }
  ++vtk_index_;
}

namespace {

/// How the OpenMP threads wait at barriers: the wall times of 2 threads depend on it on a busy
/// machine (src/cli/openmp_wait.cpp sets GOMP_SPINCOUNT when neither variable is given).
std::string openmp_wait() {
  std::string out;
  for (const char* name : {"OMP_WAIT_POLICY", "GOMP_SPINCOUNT"}) {
    if (const char* v = std::getenv(name)) {
      out += fmt::format("{}{}={}", out.empty() ? "" : " ", name, v);
    }
  }
  return out.empty() ? "libgomp default" : out;
}

/// Appends ",x" for each value, with 17 significant digits (round-trip exact): the numbers of
/// final.csv and bonds.csv.
void append_exact(std::string& row, std::initializer_list<double> values) {
  for (double x : values) {
    fmt::format_to(std::back_inserter(row), ",{:.17g}", x);
  }
}

const char* bond_cause(std::uint8_t end) {
  switch (static_cast<BondEnd>(end)) {
    case BondEnd::intact:
      return "intact";
    case BondEnd::tension:
      return "tension";
    case BondEnd::shear:
      return "shear";
    case BondEnd::separation:
      return "separation";
  }
  return "?";
}

}  // namespace

void write_final_csv(const std::string& path, const Simulation& sim) {
  const BodyStore& b = sim.bodies();
  std::vector<std::size_t> order(b.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t c) { return b.id[a] < b.id[c]; });
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error(fmt::format("cannot write {}", path));
  }
  out << "id,template,material,mass,scale,x,y,z,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz\n";
  const Scenario& sc = sim.scenario();
  for (std::size_t k : order) {
    const TemplateSpec& t = sc.templates[static_cast<std::size_t>(b.template_index[k])];
    const Vec3 &x = b.position[k], &v = b.velocity[k], &w = b.angular_velocity[k];
    const Quat& q = b.orientation[k];
    std::string row = fmt::format("{},{},{}", b.id[k], t.name,
                                  sc.materials[static_cast<std::size_t>(t.material)].name);
    append_exact(row, {b.mass[k], b.scale[k], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z, q.w, q.x,
                       q.y, q.z});
    row += '\n';
    out << row;
  }
}

void write_bonds_csv(const std::string& path, const Simulation& sim) {
  const BondStore& bs = sim.bonds();
  std::vector<std::size_t> order(bs.size());
  std::iota(order.begin(), order.end(), 0);
  // key = id << 8 | component, so key order is (id_i, sphere_i, id_j, sphere_j) order.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) {
    return std::pair{bs.key_i[a], bs.key_j[a]} < std::pair{bs.key_i[c], bs.key_j[c]};
  });
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error(fmt::format("cannot write {}", path));
  }
  out << "id_i,sphere_i,id_j,sphere_j,intact,cause,radius,fn,ftx,fty,ftz,mn,mtx,mty,mtz,nx,ny,nz\n";
  for (std::size_t k : order) {
    const std::uint64_t ki = bs.key_i[k], kj = bs.key_j[k];
    std::string row = fmt::format("{},{},{},{},{},{}", ki >> 8, ki & 0xFFu, kj >> 8, kj & 0xFFu,
                                  bs.end[k] == 0 ? 1 : 0, bond_cause(bs.end[k]));
    const Vec3 &ft = bs.ft[k], &mt = bs.mt[k], &n = bs.normal[k];
    append_exact(
        row, {bs.radius[k], bs.fn[k], ft.x, ft.y, ft.z, bs.mn[k], mt.x, mt.y, mt.z, n.x, n.y, n.z});
    row += '\n';
    out << row;
  }
}

void ResultsWriter::write_run_json(const Simulation& sim, const RunInfo& info) const {
  const bool finished = info.status == "finished";
  using nlohmann::json;
  const Scenario& sc = sim.scenario();
  json j;  // sorted keys: the provenance's place in the code does not move it in the file
  add_provenance(j, info.command_line);
  j["status"] = info.status;
  if (!info.reason.empty()) {
    j["reason"] = info.reason;
  }
  if (!info.restarted_from.empty()) {
    j["restarted_from"] = info.restarted_from;
  }
  j["scenario"] = sc.source_file;
  j["scenario_digest"] = sc.digest;
  j["seed"] = sc.simulation.seed;
  j["threads"] = info.threads;
  j["openmp_wait"] = openmp_wait();
  j["dt"] = sim.dt();
  j["rayleigh_time_step"] = sim.time_step_report().rayleigh;
  j["duration"] = sc.simulation.duration;
  j["bodies"] = sim.bodies().size();
  j["spheres"] = sim.spheres().size();
  j["neighbor_skin"] = sim.neighbors().skin();
  j["started"] = info.started;
  if (finished) {
    j["finished"] = info.finished;
    j["steps"] = info.steps;
    j["simulated_time"] = sim.time();
    j["ended_by"] = info.ended_by;
    j["wall_seconds"] = info.wall_seconds;
    j["body_steps_per_second"] = info.wall_seconds > 0.0
                                     ? static_cast<double>(sim.bodies().size()) *
                                           static_cast<double>(info.steps) / info.wall_seconds
                                     : 0.0;
    j["neighbor_builds"] = sim.neighbors().stats().builds;
    j["mesh_neighbor_builds"] = sim.neighbors().stats().mesh_builds;
    j["neighbor_widened"] = sim.neighbors().stats().widened;
    json stages;
    for (int s = 0; s < static_cast<int>(Stage::count); ++s) {
      stages[stage_name(static_cast<Stage>(s))] = sim.stage_seconds()[static_cast<std::size_t>(s)];
    }
    j["stage_seconds"] = stages;
    j["peak_memory_bytes"] = info.peak_memory_bytes;
  }
  write_file_atomic(dir_ + "/run.json", j.dump(2) + "\n");
}

void ResultsWriter::finish(const Simulation& sim, const RunInfo& info) {
  if (timeseries_) {
    std::fclose(timeseries_);
    timeseries_ = nullptr;
  }
  // Each file whole or not at all; run.json says "finished" only after the last.
  write_final_csv(dir_ + "/final.csv.tmp", sim);
  fs::rename(dir_ + "/final.csv.tmp", dir_ + "/final.csv");
  // bonds.csv only when bonds exist; one left by an earlier run in this folder would mislead.
  if (sim.bonds().size() > 0) {
    write_bonds_csv(dir_ + "/bonds.csv.tmp", sim);
    fs::rename(dir_ + "/bonds.csv.tmp", dir_ + "/bonds.csv");
  } else {
    fs::remove(dir_ + "/bonds.csv");
  }
  using nlohmann::json;
  json s;
  json geos = json::object();
  for (std::size_t g = 0; g < sim.scenario().geometries.size(); ++g) {
    const LoadStats& l = sim.load_stats()[g];
    const Vec3& f = l.peak_load.force;
    const Vec3& t = l.peak_load.torque;
    geos[sim.scenario().geometries[g].name] = {{"peak_force", l.peak},
                                               {"peak_time", l.peak_time},
                                               {"peak_force_vector", {f.x, f.y, f.z}},
                                               {"peak_torque_vector", {t.x, t.y, t.z}},
                                               {"mean_force", l.mean()},
                                               {"active_steps", l.active_steps}};
  }
  s["geometries"] = geos;
  const BondCounts bonds = sim.bond_counts();
  s["bonds"] = {
      {"formed", bonds.formed},
      {"intact", bonds.intact},
      {"broken", bonds.broken()},
      {"broken_tension", bonds.broken_tension},
      {"broken_shear", bonds.broken_shear},
      {"broken_separation", bonds.broken_separation},
      {"broken_percent", bonds.formed > 0 ? json(100.0 * static_cast<double>(bonds.broken()) /
                                                 static_cast<double>(bonds.formed))
                                          : json(nullptr)}};
  json factories = json::array();
  std::vector<std::string> warnings = sim.warnings();
  for (const FactoryReport& f : sim.factory_reports()) {
    const std::string why = f.shortfall(sim.time());
    factories.push_back({{"name", f.name},
                         {"planned", f.planned},
                         {"placed", f.placed},
                         {"failed", f.failed},
                         {"planned_mass", f.planned_mass},
                         {"placed_mass", f.placed_mass},
                         {"max_attempts", f.max_attempts},
                         {"complete", why.empty()},
                         {"message", why}});
    if (!why.empty()) {
      warnings.push_back(why);
    }
  }
  s["factories"] = factories;
  s["final_kinetic_energy"] = sim.kinetic_energy();
  s["final_time"] = sim.time();
  s["steps"] = sim.step_count();
  s["warnings"] = warnings;
  write_file_atomic(dir_ + "/summary.json", s.dump(2) + "\n");
  RunInfo done = info;
  done.status = "finished";
  write_run_json(sim, done);
}

}  // namespace clod
