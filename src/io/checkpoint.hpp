#pragma once
// Checkpoints (docs/checkpoints.md): one file that holds everything that decides the later bits
// of a run, so that a restarted run gives the same bits as one that was never stopped.
//   "CLODCKPT" | u32 format version | u64 payload bytes | payload | 16 hex digits: FNV-1a 64 of
//   everything before
// The payload is a field stream (engine/state_archive.hpp): the header (clod version, the
// scenario's state digest, step, time), the simulation's state, then the observers' (output
// counters, the byte length of timeseries.csv at the checkpoint).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"

namespace clod {

/// 3: the header is followed by the names of the scenario's templates, materials and
/// geometries (a saved state handed to another scenario, io/saved_state.hpp), and the contacts
/// carry the EEPA history (pairs.max_overlap, walls.max_overlap, read by name: a format 2 file
/// has none, and no EEPA contact can be in it, so the history starts at zero). Restarts read 2.
constexpr std::uint32_t kCheckpointFormat = 3;
constexpr std::uint32_t kCheckpointFormatOldest = 2;

/// What the results writer has written by the checkpoint (restored with the simulation).
struct ObserverState {
  std::uint64_t timeseries_bytes = 0;  ///< timeseries.csv's length
  int vtk_index = 0;                   ///< next VTK frame number
  /// Per VTK series (in the writer's order): the frames written, time and file.
  std::vector<std::vector<std::pair<double, std::string>>> series;
  /// The quiet stop's watch (run_driver.cpp, simulation.stop_when_quiet): {since when it has been
  /// quiet (s, -1: not), bonds broken at the last check}; empty before its first check.
  std::vector<double> quiet;
};

struct CheckpointInfo {
  std::string path;
  std::uint32_t format = 0;
  std::string clod_version;
  std::string scenario_digest;
  std::int64_t step = 0;
  double time = 0.0;
  std::uint64_t bytes = 0;
};

/// What a checkpoint (format 3 on) says of its scenario by name: the templates, materials and
/// geometries (in the scenario's order), and the geometry of each wall primitive and mesh wall
/// of the simulation (in its order): what a saved state means to another scenario.
struct CheckpointNames {
  std::vector<std::string> templates, materials, geometries;
  std::vector<std::int32_t> primitive_geometry, mesh_geometry;
};

/// The payload of a checkpoint file after the checks that need no simulation (magic, format,
/// length, checksum); `format` gets its version. Throws InputError naming the file.
std::string checkpoint_payload(const std::string& path, std::uint32_t& format);
/// Reads the header (and, from format 3 on, the names) at the start of a payload.
CheckpointInfo read_checkpoint_header(StateReader& r, std::uint32_t format, CheckpointNames& names);

/// Writes `path` through a temporary file that is renamed into place (a kill during the write
/// leaves the earlier checkpoints as they were). Returns the file's size in bytes.
std::uint64_t write_checkpoint(const std::string& path, const Simulation& sim,
                               const ObserverState& observers);

/// Reads and checks a checkpoint (magic, format, length, checksum, the scenario's state digest)
/// and restores `sim` (built anew from the same scenario) and `observers`. Throws InputError
/// naming the file for every mismatch; the file-level checks and the digest come before `sim` is
/// touched, a field that does not fit leaves it unusable.
CheckpointInfo read_checkpoint(const std::string& path, Simulation& sim, ObserverState& observers);

/// The checkpoints of a results folder, newest (highest step) first.
std::vector<std::string> list_checkpoints(const std::string& results_dir);
/// The newest checkpoint of a results folder that passes its checksum (damaged ones are skipped
/// with a warning in `skipped`); empty when there is none.
std::string newest_valid_checkpoint(const std::string& results_dir,
                                    std::vector<std::string>& skipped);
/// checkpoints/checkpoint_<step>.clod of a results folder.
std::string checkpoint_path(const std::string& results_dir, std::int64_t step);
/// Removes all but the newest `keep` checkpoints of a results folder.
void prune_checkpoints(const std::string& results_dir, int keep);

}  // namespace clod
