// clod._clod.Simulation (a simulation stepped from Python, its stores as numpy arrays) and
// clod._clod.run (the `clod run` path: io/run_driver with the results folder).
#include <fmt/format.h>
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "bind.hpp"
#include "core/error.hpp"
#include "engine/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/results.hpp"
#include "io/run_driver.hpp"
#include "model/validate.hpp"

namespace clod::python {
namespace {

/// s of wall time between two looks at Python's signals while stepping: short enough that
/// Ctrl-C feels immediate, long enough that taking the GIL costs nothing measurable.
constexpr double kSignalEvery = 0.05;

/// A read-only numpy view of `count` rows of `cols` values of type T starting at `data`, `stride`
/// bytes apart, kept alive by `owner` (no copy).
template <typename T>
py::array view(const void* data, std::size_t count, std::vector<py::ssize_t> shape_tail,
               std::size_t stride, const py::handle& owner) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count)};
  std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(stride)};
  py::ssize_t inner = sizeof(T);
  for (auto it = shape_tail.rbegin(); it != shape_tail.rend(); ++it) {
    strides.insert(strides.begin() + 1, inner);
    inner *= *it;
  }
  shape.insert(shape.end(), shape_tail.begin(), shape_tail.end());
  py::array a(py::dtype::of<T>(), shape, strides, static_cast<const T*>(data), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

py::array vec3s(const std::vector<Vec3>& v, const py::handle& owner) {
  return view<double>(v.data(), v.size(), {3}, sizeof(Vec3), owner);
}

template <typename T>
py::array scalars(const std::vector<T>& v, const py::handle& owner) {
  return view<T>(v.data(), v.size(), {}, sizeof(T), owner);
}

int geometry_index(const Simulation& sim, const std::string& name) {
  const auto& gs = sim.scenario().geometries;
  for (std::size_t g = 0; g < gs.size(); ++g) {
    if (gs[g].name == name) {
      return static_cast<int>(g);
    }
  }
  throw py::key_error("no geometry '" + name + "' in the scenario");
}

/// The Python object that owns one engine Simulation.
class PySimulation {
 public:
  PySimulation(const LoadedScenario& s, const std::string& restart) : scenario_(s) {
    require_valid(scenario_.load.scenario);
    py::gil_scoped_release nogil;
    sim_ = std::make_unique<Simulation>(scenario_.load.scenario);
    if (!restart.empty()) {
      ObserverState observers;
      read_checkpoint(restart, *sim_, observers);
    }
  }
  Simulation& sim() { return *sim_; }
  const LoadedScenario& scenario() const { return scenario_; }

  /// n steps with the GIL released; Python's signal handlers run every kSignalEvery s between
  /// two steps, and one that raises (KeyboardInterrupt) ends the call after the step that was
  /// running, with a checkpoint in `checkpoint_dir` when given.
  std::int64_t step(std::int64_t n, int threads, const std::string& checkpoint_dir) {
    std::optional<py::error_already_set> error;
    std::string aborted;
    std::int64_t done = 0;
    {
      const ThreadCount tc(threads);
      py::gil_scoped_release nogil;
      double polled = omp_get_wtime();
      while (done < n) {
        sim_->step();
        ++done;
        const HealthIssue issue = sim_->check_motion();
        if (issue) {
          aborted =
              fmt::format("step {}, t = {:.6g} s: body {} moves at {:.4g} m/s (limit {:.4g}); {}",
                          sim_->step_count(), sim_->time(), issue.body_id, issue.value, issue.limit,
                          sim_->likely_cause(issue));
          break;
        }
        if (done < n && omp_get_wtime() - polled >= kSignalEvery) {
          polled = omp_get_wtime();
          const py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) {
            error.emplace();
            break;
          }
        }
      }
    }
    if (!aborted.empty()) {
      throw RunAborted(aborted);
    }
    if (error) {
      if (!checkpoint_dir.empty()) {
        const std::string path = checkpoint_path(checkpoint_dir, sim_->step_count());
        std::filesystem::create_directories(std::filesystem::path(path).parent_path());
        write_checkpoint(path, *sim_, ObserverState{});
      }
      throw *error;
    }
    return done;
  }

 private:
  LoadedScenario scenario_;
  std::unique_ptr<Simulation> sim_;
};

py::dict progress_dict(const Simulation& sim, std::int64_t total, double started,
                       std::int64_t first) {
  const double wall = omp_get_wtime() - started;
  const double frac =
      static_cast<double>(sim.step_count()) / static_cast<double>(std::max<std::int64_t>(1, total));
  const double done = static_cast<double>(sim.step_count() - first);
  py::dict d;
  d["step"] = sim.step_count();
  d["steps"] = total;
  d["time"] = sim.time();
  d["duration"] = sim.scenario().simulation.duration;
  d["fraction"] = frac;
  d["wall_seconds"] = wall;
  d["body_steps_per_second"] =
      wall > 0 ? static_cast<double>(sim.bodies().size()) * done / wall : 0.0;
  const double remaining = static_cast<double>(total - sim.step_count());
  d["eta_seconds"] =
      done > 0 ? py::object(py::float_(wall * remaining / done)) : py::object(py::none());
  return d;
}

struct RunArgs {
  std::string out;
  int threads = 0;
  bool quiet = true;
  py::object progress;
  double progress_every = 1.0;
  std::string restart;
  bool resume = false;
  std::string command_line;
};

/// `clod run` from Python: the same set-up checks, folder lock, run driver and results folder.
py::dict run(const LoadedScenario& s, const RunArgs& a) {
  const Scenario& sc = s.load.scenario;
  require_valid(sc);
  std::optional<py::error_already_set> error;
  py::list warnings;
  for (const std::string& w : s.load.warnings) {
    warnings.append(w);
  }
  const bool has_progress = !a.progress.is_none() && PyCallable_Check(a.progress.ptr()) != 0;
  RunReport rep;
  std::vector<std::string> later_warnings;
  std::string restarted_from;
  int threads = 0;
  {
    const ThreadCount tc(a.threads);
    threads = omp_get_max_threads();
    py::gil_scoped_release nogil;
    Simulation sim(sc);
    ObserverState observers;
    if (a.resume) {
      std::vector<std::string> skipped;
      restarted_from = newest_valid_checkpoint(a.out, skipped);
      later_warnings.insert(later_warnings.end(), skipped.begin(), skipped.end());
      if (restarted_from.empty()) {
        throw InputError(SourceLocation{a.out, 0, 0}, "resume",
                         "no valid checkpoint in checkpoints/ (set output.checkpoint_every, or "
                         "stop the run with KeyboardInterrupt to write one)");
      }
    } else if (!a.restart.empty()) {
      restarted_from = a.restart;
    }
    if (!restarted_from.empty()) {
      read_checkpoint(restarted_from, sim, observers);
    }
    const FolderLock lock(a.out, "out");
    later_warnings.insert(later_warnings.end(), sim.warnings().begin(), sim.warnings().end());
    const std::int64_t total =
        std::max<std::int64_t>(1, std::llround(sc.simulation.duration / sim.dt()));
    const std::int64_t first = sim.step_count();
    const double started = omp_get_wtime();
    double shown = started;
    RunOptions opt;
    opt.out_dir = a.out;
    opt.quiet = a.quiet;
    opt.command_line = a.command_line;
    opt.checkpoint_on_signal = false;  // Python's own handlers, looked at in `poll`
    opt.resume = restarted_from.empty() ? nullptr : &observers;
    opt.restarted_from = restarted_from;
    opt.poll_every = kSignalEvery;
    opt.poll = [&](const Simulation& now) -> std::string {
      const py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        error.emplace();
        return error->matches(PyExc_KeyboardInterrupt) ? "KeyboardInterrupt"
                                                       : "a signal handler raised";
      }
      if (has_progress && omp_get_wtime() - shown >= a.progress_every) {
        shown = omp_get_wtime();
        try {
          a.progress(progress_dict(now, total, started, first));
        } catch (py::error_already_set& e) {
          error.emplace(std::move(e));
          // Ctrl-C may land while the callback runs: it is still an interrupt.
          return error->matches(PyExc_KeyboardInterrupt)
                     ? std::string("KeyboardInterrupt")
                     : "the progress callback raised " +
                           py::str(error->type().attr("__name__")).cast<std::string>();
        }
      }
      return {};
    };
    rep = run_to_end(sim, opt);
    for (const FactoryReport& f : sim.factory_reports()) {
      const std::string why = f.shortfall(sim.time());
      if (!why.empty()) {
        later_warnings.push_back(why);
      }
    }
    if (has_progress && !error) {
      const py::gil_scoped_acquire gil;
      a.progress(progress_dict(sim, total, started, first));
    }
  }
  if (error) {
    throw *error;
  }
  for (const std::string& w : later_warnings) {
    warnings.append(w);
  }
  py::dict d;
  d["out"] = a.out;
  d["steps"] = rep.steps;
  d["wall_seconds"] = rep.wall_seconds;
  d["body_steps_per_second"] = rep.body_steps_per_second;
  d["checkpoints"] = rep.checkpoints;
  d["checkpoint_seconds"] = rep.checkpoint_seconds;
  d["checkpoint_bytes"] = rep.checkpoint_bytes;
  d["threads"] = threads;
  d["restarted_from"] = restarted_from;
  d["warnings"] = warnings;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  using S = PySimulation;
  auto sim = [](py::object& self) -> Simulation& { return self.cast<S&>().sim(); };
  py::class_<S>(m, "Simulation")
      .def(py::init<const LoadedScenario&, const std::string&>(), py::arg("scenario"),
           py::arg("restart") = "")
      .def("step", &S::step, py::arg("n") = 1, py::arg("threads") = 0,
           py::arg("checkpoint_dir") = "")
      .def_property_readonly("time", [](S& s) { return s.sim().time(); })
      .def_property_readonly("step_count", [](S& s) { return s.sim().step_count(); })
      .def_property_readonly("dt", [](S& s) { return s.sim().dt(); })
      .def_property_readonly(
          "steps_total",
          [](S& s) { return std::llround(s.sim().scenario().simulation.duration / s.sim().dt()); })
      .def_property_readonly("body_count", [](S& s) { return s.sim().bodies().size(); })
      .def_property_readonly("sphere_count", [](S& s) { return s.sim().spheres().size(); })
      .def_property_readonly("geometries",
                             [](S& s) {
                               std::vector<std::string> names;
                               for (const GeometrySpec& g : s.sim().scenario().geometries) {
                                 names.push_back(g.name);
                               }
                               return names;
                             })
      .def_property_readonly(
          "positions", [sim](py::object self) { return vec3s(sim(self).bodies().position, self); })
      .def_property_readonly(
          "velocities", [sim](py::object self) { return vec3s(sim(self).bodies().velocity, self); })
      .def_property_readonly(
          "angular_velocities",
          [sim](py::object self) { return vec3s(sim(self).bodies().angular_velocity, self); })
      .def_property_readonly(
          "forces", [sim](py::object self) { return vec3s(sim(self).bodies().force, self); })
      .def_property_readonly(
          "torques", [sim](py::object self) { return vec3s(sim(self).bodies().torque, self); })
      .def_property_readonly("orientations",
                             [sim](py::object self) {
                               const auto& q = sim(self).bodies().orientation;
                               return view<double>(q.data(), q.size(), {4}, sizeof(Quat), self);
                             })
      .def_property_readonly(
          "masses", [sim](py::object self) { return scalars(sim(self).bodies().mass, self); })
      .def_property_readonly(
          "scales", [sim](py::object self) { return scalars(sim(self).bodies().scale, self); })
      .def_property_readonly(
          "ids", [sim](py::object self) { return scalars(sim(self).bodies().id, self); })
      .def_property_readonly(
          "template_indices",
          [sim](py::object self) { return scalars(sim(self).bodies().template_index, self); })
      .def_property_readonly(
          "sphere_positions",
          [sim](py::object self) { return vec3s(sim(self).spheres().position, self); })
      .def_property_readonly(
          "sphere_radii",
          [sim](py::object self) { return scalars(sim(self).spheres().radius, self); })
      .def_property_readonly(
          "sphere_bodies",
          [sim](py::object self) { return scalars(sim(self).spheres().body, self); })
      .def_property_readonly(
          "loads",
          [sim](py::object self) {
            const auto& l = sim(self).loads();
            return view<double>(l.data(), l.size(), {2, 3}, sizeof(GeometryLoad), self);
          })
      .def("mesh_vertices",
           [sim](py::object self, const std::string& name) {
             Simulation& s = sim(self);
             const int mesh = s.mesh_of(geometry_index(s, name));
             if (mesh < 0) {
               throw py::key_error("geometry '" + name + "' is not a mesh");
             }
             return vec3s(s.meshes()[static_cast<std::size_t>(mesh)].vertices, self);
           })
      .def("mesh_triangles",
           [sim](py::object self, const std::string& name) {
             Simulation& s = sim(self);
             const int mesh = s.mesh_of(geometry_index(s, name));
             if (mesh < 0) {
               throw py::key_error("geometry '" + name + "' is not a mesh");
             }
             const auto& t = s.meshes()[static_cast<std::size_t>(mesh)].triangles;
             return view<std::int32_t>(t.data(), t.size(), {3}, sizeof(Triangle), self);
           })
      .def("set_velocity",
           [](S& s, const std::string& name, const std::array<double, 3>& v) {
             s.sim().set_mesh_velocity(geometry_index(s.sim(), name), Vec3{v[0], v[1], v[2]});
           })
      .def("geometry_velocity",
           [](S& s, const std::string& name) {
             const Simulation& sim = s.sim();
             const Vec3 v = sim.scenario()
                                .geometries[static_cast<std::size_t>(geometry_index(sim, name))]
                                .motion.translation_velocity(sim.time());
             return std::array<double, 3>{v.x, v.y, v.z};
           })
      .def("kinetic_energy", [](S& s) { return s.sim().kinetic_energy(); })
      .def("contact_count", [](S& s) { return s.sim().contact_count(); })
      .def("max_overlap", [](S& s) { return s.sim().max_overlap(); })
      .def("step_ratio", [](S& s) { return s.sim().step_ratio(); })
      // The lists checked by brute force (Simulation::audit_neighbors): for a suspected missed
      // contact, every Nth step of a real case.
      .def("audit_neighbors",
           [](S& s) {
             const NeighborAudit a = s.sim().audit_neighbors();
             py::dict d;
             d["touching_pairs"] = a.touching_pairs;
             d["missed_pairs"] = a.missed_pairs;
             d["touching_walls"] = a.touching_walls;
             d["missed_walls"] = a.missed_walls;
             d["touching_triangles"] = a.touching_triangles;
             d["missed_triangles"] = a.missed_triangles;
             return d;
           })
      .def("checkpoint",
           [](S& s, const std::string& path) {
             return write_checkpoint(path, s.sim(), ObserverState{});
           })
      .def("write_final_csv", [](S& s, const std::string& path) { write_final_csv(path, s.sim()); })
      .def("write_vtu", [](S& s, const std::string& path) { write_particles_vtu(path, s.sim()); });

  m.def(
      "run",
      [](const LoadedScenario& s, const std::string& out, int threads, py::object progress,
         double progress_every, bool quiet, const std::string& restart, bool resume,
         const std::string& command_line) {
        return run(s, RunArgs{out, threads, quiet, std::move(progress), progress_every, restart,
                              resume, command_line});
      },
      py::arg("scenario"), py::arg("out"), py::arg("threads") = 0, py::arg("progress") = py::none(),
      py::arg("progress_every") = 1.0, py::arg("quiet") = true, py::arg("restart") = "",
      py::arg("resume") = false, py::arg("command_line") = "");
}

}  // namespace clod::python
