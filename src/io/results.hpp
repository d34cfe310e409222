#pragma once
// The results folder of one run (DESIGN.md "Results folder"): run.json, timeseries.csv,
// summary.json, final.csv, bonds.csv and vtk/. Observers: they read the simulation between steps
// only.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "engine/simulation.hpp"
#include "io/checkpoint.hpp"
#include "io/vtk.hpp"

namespace clod {

/// How a run was made, for run.json.
struct RunInfo {
  /// running, finished, failed (`reason` says why) or interrupted (a signal, or found stale by a
  /// later command); a folder whose run.json does not say "finished" holds no finished results.
  std::string status = "running";
  std::string reason;
  std::string restarted_from;  ///< the checkpoint a restarted run continued from
  std::string command_line;
  int threads = 1;
  std::string started;   ///< ISO 8601, UTC
  std::string finished;  ///< ISO 8601, UTC; empty while running
  double wall_seconds = 0.0;
  std::int64_t steps = 0;
  std::size_t peak_memory_bytes = 0;
  /// What ended a finished run: the duration, or the quiet stop (simulation.stop_when_quiet).
  std::string ended_by = "duration";
};

class ResultsWriter {
 public:
  /// Creates the folder (and vtk/ when VTK is on), writes run.json with status "running". A fresh
  /// run removes the results and checkpoints of an earlier run in the folder first; a restarted
  /// one (`resume`) cuts timeseries.csv back to its length at the checkpoint and goes on.
  ResultsWriter(std::string directory, const Simulation& sim, const RunInfo& info,
                const ObserverState* resume = nullptr);
  ~ResultsWriter();
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;

  void sample(const Simulation& sim);     ///< one timeseries.csv row
  void vtk_frame(const Simulation& sim);  ///< particles and every geometry
  /// final.csv, bonds.csv, summary.json, each through a temporary file, and then the finished
  /// run.json.
  void finish(const Simulation& sim, const RunInfo& info);
  /// run.json with `info.status` (failed, interrupted) and its reason.
  void set_status(const Simulation& sim, const RunInfo& info) const { write_run_json(sim, info); }
  /// What a checkpoint must hold of the writer (flushes timeseries.csv).
  ObserverState observer_state();
  const std::string& directory() const { return dir_; }

 private:
  void write_run_json(const Simulation& sim, const RunInfo& info) const;
  void open_timeseries(const Simulation& sim, const ObserverState* resume);
  /// Every VTK series in a fixed order (particles, bonds, bodies, geometries).
  std::vector<VtkSeries*> all_series();

  std::string dir_;
  std::FILE* timeseries_ = nullptr;
  int vtk_index_ = 0;
  std::unique_ptr<VtkSeries> particle_series_;
  std::unique_ptr<VtkSeries> bond_series_;  ///< when any pair bonds
  std::unique_ptr<VtkSeries> body_series_;
  std::vector<VtkSeries> geometry_series_;
};

/// final.csv alone (used by the writer; public for tests).
void write_final_csv(const std::string& path, const Simulation& sim);
/// bonds.csv alone: every bond ever formed, in (id_i, sphere_i, id_j, sphere_j) order, with its
/// state and stored loads (docs/results.md).
void write_bonds_csv(const std::string& path, const Simulation& sim);
/// Current UTC time as ISO 8601.
std::string utc_now();
/// Peak resident set size of this process (bytes), 0 when unknown.
std::size_t peak_memory_bytes();

}  // namespace clod
