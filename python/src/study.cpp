// clod._clod.experiment and clod._clod.sweep: the functions `clod experiment` and `clod sweep`
// call (study/experiment/experiment.hpp, study/sweep/sweep.hpp), with the GIL released while they
// run.
#include <pybind11/stl.h>

#include <filesystem>

#include "bind.hpp"
#include "study/experiment/experiment.hpp"
#include "study/sweep/sweep.hpp"

namespace clod::python {

void bind_study(py::module_& m) {
  m.def("experiment_names", &study::experiment_names);
  m.def("uses_disk", &study::uses_disk);
  m.def("experiment_keys", [](const std::string& name) {
    py::list out;
    for (const study::ParamDef& d : study::experiment_keys(name)) {
      py::dict e;
      e["key"] = d.key;
      e["default"] = d.value;
      e["unit"] = d.unit;
      e["help"] = d.help;
      e["min"] = d.min;
      e["max"] = d.max;
      e["ours"] = d.ours;
      out.append(e);
    }
    return out;
  });
  m.def(
      "experiment",
      [](const std::string& name, const std::string& profile, double magnification,
         const std::string& opener, double speed, int replicate, const std::string& out,
         const std::string& cache, const std::vector<std::string>& sets, int threads, bool quiet) {
        study::ExperimentOptions o;
        o.name = name;
        o.disk.profile = profile;
        o.disk.magnification = magnification;
        o.disk.stl = opener;
        o.speed_kmh = speed;
        o.replicate = replicate;
        o.out = out;
        o.cache = cache;
        o.sets = sets;
        o.quiet = quiet;
        o.command_line = "python: clod.experiment('" + name + "')";
        study::ExperimentOutcome r;
        {
          const ThreadCount tc(threads);
          const py::gil_scoped_release nogil;
          r = study::run_experiment(o);
        }
        py::dict d;
        d["out"] = r.out;
        d["wall_seconds"] = r.wall_seconds;
        py::list headline;
        for (const study::Figure& f : r.headline) {
          py::dict e;
          e["key"] = f.key;
          e["value"] = f.value;
          e["unit"] = f.unit;
          e["what"] = f.what;
          headline.append(e);
        }
        d["headline"] = headline;
        return d;
      },
      py::arg("name"), py::arg("profile") = "original", py::arg("magnification") = 1000.0,
      py::arg("opener") = "", py::arg("speed") = 0.0, py::arg("replicate") = 1, py::arg("out") = "",
      py::arg("cache") = "", py::arg("sets") = std::vector<std::string>{}, py::arg("threads") = 0,
      py::arg("quiet") = true);
  m.def(
      "sweep",
      [](const std::string& study, const std::string& out, const std::string& cache, int jobs,
         int threads, int shard_k, int shard_n, bool dry_run, bool aggregate_only, bool quiet,
         const std::string& executable) {
        study::SweepOptions o;
        o.study = study;
        // The folder `clod sweep` would choose (study/sweep/sweep.cpp), so that Python can read it.
        o.out = out.empty() ? (std::filesystem::path("results") /
                               ("sweep-" + study::load_sweep_plan(study).name))
                                  .string()
                            : out;
        o.cache = cache;
        o.jobs = jobs;
        o.threads = threads;
        o.shard_k = shard_k;
        o.shard_n = shard_n;
        o.dry_run = dry_run;
        o.aggregate_only = aggregate_only;
        o.quiet = quiet;
        o.executable = executable;
        o.command_line = "python: clod.sweep('" + study + "')";
        int code = 0;
        {
          const py::gil_scoped_release nogil;
          code = study::run_sweep(o);
        }
        return py::make_tuple(code, o.out);
      },
      py::arg("study"), py::arg("out") = "", py::arg("cache") = "", py::arg("jobs") = 0,
      py::arg("threads") = 0, py::arg("shard_k") = 0, py::arg("shard_n") = 1,
      py::arg("dry_run") = false, py::arg("aggregate_only") = false, py::arg("quiet") = true,
      py::arg("executable") = "");
}

}  // namespace clod::python
