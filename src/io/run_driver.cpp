#include "io/run_driver.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "core/error.hpp"
#include "io/quiet_stop.hpp"
#include "io/results.hpp"
#include "io/vtk.hpp"

namespace clod {
namespace {

/// Steps between two events every `interval` seconds of simulated time (0 = never).
std::int64_t every_steps(double interval, double dt) {
  if (interval <= 0.0) {
    return 0;
  }
  return std::max<std::int64_t>(1, std::llround(interval / dt));
}

std::string format_duration(double s) {
  if (!std::isfinite(s)) {
    return "?";
  }
  if (s < 60) {
    return fmt::format("{:.0f} s", s);
  }
  if (s < 3600) {
    return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
  }
  return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(s, 3600) / 60);
}

/// Progress: on a terminal, one line rewritten twice a second; otherwise a line every 10 s.
class Progress {
 public:
  Progress(bool quiet, double after)
      : quiet_(quiet), after_(after), tty_(isatty(fileno(stderr)) != 0) {}
  void update(const Simulation& sim, std::int64_t total_steps, double start, bool last) {
    if (quiet_) {
      return;
    }
    const double now = omp_get_wtime();
    const double elapsed = now - start;
    if (elapsed < after_ && !shown_) {
      return;
    }
    const double interval = tty_ ? 0.5 : 10.0;
    if (!last && shown_ && now - last_ < interval) {
      return;
    }
    if (last && !shown_) {
      return;  // a short run: the closing line says it all
    }
    last_ = now;
    shown_ = true;
    const double frac = static_cast<double>(sim.step_count()) /
                        static_cast<double>(std::max<std::int64_t>(1, total_steps));
    const double rate = static_cast<double>(sim.bodies().size()) *
                        static_cast<double>(sim.step_count() - first_step_) /
                        std::max(1e-9, elapsed);
    const double eta = frac > 0 ? elapsed * (1.0 - frac) / frac : NAN;
    const std::string line =
        fmt::format("t = {:.6g} s ({:5.1f} %)  step {}  {:.3g} body-steps/s  ETA {}", sim.time(),
                    100.0 * frac, sim.step_count(), rate, format_duration(eta));
    if (tty_) {
      std::fprintf(stderr, "\r%s   %s", line.c_str(), last ? "\n" : "");
    } else {
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
  }
  void set_first_step(std::int64_t s) { first_step_ = s; }

 private:
  bool quiet_;
  double after_;
  bool tty_;
  bool shown_ = false;
  double last_ = 0.0;
  std::int64_t first_step_ = 0;
};

/// SIGINT / SIGTERM: remembered, acted on between two steps.
volatile std::sig_atomic_t g_signal = 0;
extern "C" void remember_signal(int sig) { g_signal = sig; }

/// Installs the handlers for the run's lifetime and puts the earlier ones back.
class SignalGuard {
 public:
  explicit SignalGuard(bool on) : on_(on) {
    g_signal = 0;
    if (on_) {
      old_int_ = std::signal(SIGINT, remember_signal);
      old_term_ = std::signal(SIGTERM, remember_signal);
    }
  }
  ~SignalGuard() {
    if (on_) {
      std::signal(SIGINT, old_int_);
      std::signal(SIGTERM, old_term_);
    }
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  bool on_;
  void (*old_int_)(int) = SIG_DFL;
  void (*old_term_)(int) = SIG_DFL;
};

/// Overlaps relative to the smaller radius: a warning above the first, a stop above the second
/// (one radius deep, the smaller sphere's centre has crossed the other's surface or the wall: the
/// contact normal no longer says which side it is on). Soft specimens pressed into shape reach
/// half a radius without anything being wrong (the straw tube's press): their scenarios raise the
/// warning's level (simulation.overlap_warning, 0.25 by default).
constexpr double kOverlapStop = 1.0;
/// Steps between two overlap checks (a pass over the contacts; the motion check runs every step).
constexpr std::int64_t kOverlapEvery = 64;
/// A mesh touching particles may move at most this fraction of the smallest radius in one step.
constexpr double kMeshStep = 0.5;
/// dt x omega_max (Simulation::check_step) that draws a warning, once per run. Velocity Verlet
/// loses stability at 2 for one undamped spring, and the tangential springs with the spheres'
/// rotation ring faster than the normal ones counted. Measured: the EEPA bed pressed at its
/// default step reaches 1.25 and is converged (the density it keeps changes by 0.03 % at 0.8 of
/// the step); the JKR soil pressed to 1028 kg/m^3 at 0.2 of the Rayleigh step heats up (kinetic
/// energy 1e-4 J at 0.68, 0.014 J at 0.92, 1.5 J at 1.52); the EEPA bed at 0.2 blew up.
constexpr double kStepWarning = 1.5;

/// The warnings given once per run.
struct Warned {
  bool overlap = false;
  bool step = false;
};

std::string describe(const HealthIssue& h, const Simulation& sim) {
  switch (h.kind) {
    case HealthIssue::Kind::non_finite:
      return fmt::format("body {} has a non-finite position or velocity", h.body_id);
    case HealthIssue::Kind::too_fast:
      return fmt::format(
          "body {} moves at {:.4g} m/s, above {:.4g} m/s ({:.0f} x the fastest "
          "speed of the scenario)",
          h.body_id, h.value, h.limit, Simulation::kSpeedFactor);
    case HealthIssue::Kind::overlap:
      return fmt::format(
          "body {} overlaps {} by {:.3g} of its radius (limit {:.3g})", h.body_id,
          h.mesh_geometry >= 0
              ? "the mesh '" +
                    sim.scenario().geometries[static_cast<std::size_t>(h.mesh_geometry)].name + "'"
              : std::string("a neighbour or wall"),
          h.value, h.limit);
    case HealthIssue::Kind::mesh_too_fast:
      return fmt::format(
          "the mesh '{}' touches body {} and moves {:.3g} of the smallest radius "
          "in one step (limit {:.3g})",
          sim.scenario().geometries[static_cast<std::size_t>(h.mesh_geometry)].name, h.body_id,
          h.value, h.limit);
    case HealthIssue::Kind::stiff_step:
      return fmt::format(
          "dt x omega_max is {:.3g} for the contacts of body {} (warning above {:.3g}, unstable "
          "from 2): its overlaps have stiffened them beyond what the Rayleigh step assumes; lower "
          "simulation.time_step.rayleigh_fraction",
          h.value, h.body_id, h.limit);
    case HealthIssue::Kind::none:
      break;
  }
  return "?";
}

/// The blow-up checks after a step: the motion and the meshes every step, the overlaps every
/// kOverlapEvery steps (the first deep one warned about once, through `warned_overlap`).
void warn_once(bool& warned, const HealthIssue& h, const Simulation& sim) {
  if (h && !warned) {
    warned = true;
    std::fprintf(stderr, "clod: warning: step %lld, t = %.6g s: %s\n",
                 static_cast<long long>(sim.step_count()), sim.time(), describe(h, sim).c_str());
  }
}

HealthIssue check_health(const Simulation& sim, Warned& warned) {
  const std::int64_t s = sim.step_count();
  HealthIssue issue = sim.check_motion();
  if (!issue) {
    issue = sim.check_meshes(kMeshStep);
  }
  if (!issue && s % kOverlapEvery == 0) {
    const HealthIssue deep = sim.check_overlaps(sim.scenario().simulation.overlap_warning);
    if (deep && deep.value > kOverlapStop) {
      issue = deep;
      issue.limit = kOverlapStop;
    } else {
      warn_once(warned.overlap, deep, sim);
    }
    warn_once(warned.step, sim.check_step(kStepWarning), sim);
  }
  return issue;
}

}  // namespace

RunReport run_to_end(Simulation& sim, const RunOptions& opt) {
  const Scenario& sc = sim.scenario();
  const double dt = sim.dt();
  const std::int64_t total = std::max<std::int64_t>(1, std::llround(sc.simulation.duration / dt));
  const double ts_every = sc.output.timeseries_every > 0.0 ? sc.output.timeseries_every
                                                           : sc.simulation.duration / 100.0;
  const std::int64_t sample_every = every_steps(ts_every, dt);
  const std::int64_t vtk_every = every_steps(sc.output.vtk_every, dt);
  const std::int64_t checkpoint_every = every_steps(sc.output.checkpoint_every, dt);

  RunInfo info;
  info.command_line = opt.command_line;
  info.threads = omp_get_max_threads();
  info.started = utc_now();
  info.restarted_from = opt.restarted_from;
  ResultsWriter writer(opt.out_dir, sim, info, opt.resume);
  if (!opt.resume) {
    writer.sample(sim);
    if (vtk_every > 0) {
      writer.vtk_frame(sim);
    }
  }
  RunReport rep;
  QuietWatch quiet(sc.simulation.stop_when_quiet);
  if (opt.resume != nullptr) {
    quiet.restore(opt.resume->quiet);
  }
  auto checkpoint = [&](const std::string& path) {
    const double t0 = omp_get_wtime();
    ObserverState o = writer.observer_state();
    o.quiet = quiet.state();
    rep.checkpoint_bytes = write_checkpoint(path, sim, o);
    rep.checkpoint_seconds += omp_get_wtime() - t0;
    ++rep.checkpoints;
  };

  SignalGuard signals(opt.checkpoint_on_signal);
  Progress progress(opt.quiet, opt.progress_after);
  progress.set_first_step(sim.step_count());
  const double start = omp_get_wtime();
  const std::int64_t first = sim.step_count();
  Warned warned;
  double polled = start;
  double saved = start;  // wall time of the last checkpoint_wall_every checkpoint
  while (sim.step_count() < total) {
    sim.step();
    if (opt.on_step) {
      opt.on_step(sim);
    }
    const std::int64_t s = sim.step_count();
    const HealthIssue issue = check_health(sim, warned);
    if (issue) {
      // The state that blew up, for inspection (not in checkpoints/: a resume must not take it).
      const std::string stem = fmt::format("{}/blowup_{:06d}", opt.out_dir, s);
      checkpoint(stem + ".clod");
      write_particles_vtu(stem + ".vtu", sim);
      info.status = "failed";
      info.reason =
          fmt::format("step {}, t = {:.6g} s: {}; {} (state in {}.clod and {}.vtu)", s, sim.time(),
                      describe(issue, sim), sim.likely_cause(issue), stem, stem);
      writer.set_status(sim, info);
      throw RunAborted("blow-up at " + info.reason);
    }
    const bool ended_quiet = quiet.done(sim);
    const bool last = s == total || ended_quiet;
    if (ended_quiet) {
      info.ended_by = fmt::format(
          "quiet: nothing changed since t = {:.6g} s "
          "(simulation.stop_when_quiet)",
          quiet.quiet_since());
    }
    if ((sample_every > 0 && s % sample_every == 0) || last) {
      writer.sample(sim);
    }
    if (vtk_every > 0 && (s % vtk_every == 0 || last)) {
      writer.vtk_frame(sim);
    }
    if (last && sc.output.final_checkpoint) {
      checkpoint(checkpoint_path(opt.out_dir, s));  // the state another scenario starts from
    }
    const bool by_steps = checkpoint_every > 0 && s % checkpoint_every == 0;
    const bool by_wall = opt.checkpoint_wall_every > 0.0 && (s & 63) == 0 &&
                         omp_get_wtime() - saved >= opt.checkpoint_wall_every;
    if ((by_steps || by_wall) && !last) {
      checkpoint(checkpoint_path(opt.out_dir, s));
      prune_checkpoints(opt.out_dir, sc.output.checkpoint_keep);
      saved = omp_get_wtime();
    }
    if (!last && opt.poll && omp_get_wtime() - polled >= opt.poll_every) {
      polled = omp_get_wtime();
      rep.stopped_by = opt.poll(sim);
    }
    if ((g_signal != 0 || !rep.stopped_by.empty()) && !last) {
      rep.signal = g_signal;
      const std::string path = checkpoint_path(opt.out_dir, s);
      checkpoint(path);
      prune_checkpoints(opt.out_dir, sc.output.checkpoint_keep);
      info.status = "interrupted";
      info.reason = fmt::format("{} at step {}, t = {:.6g} s; checkpoint {}",
                                g_signal == SIGINT    ? "SIGINT"
                                : g_signal == SIGTERM ? "SIGTERM"
                                                      : rep.stopped_by,
                                s, sim.time(), path);
      writer.set_status(sim, info);
      break;
    }
    if ((s & 63) == 0 || last) {
      progress.update(sim, total, start, last);
    }
    if (ended_quiet) {
      break;
    }
  }
  rep.wall_seconds = omp_get_wtime() - start;
  rep.steps = sim.step_count() - first;
  rep.body_steps_per_second = rep.wall_seconds > 0
                                  ? static_cast<double>(sim.bodies().size()) *
                                        static_cast<double>(rep.steps) / rep.wall_seconds
                                  : 0.0;
  if (rep.signal != 0 || !rep.stopped_by.empty()) {
    return rep;
  }
  info.finished = utc_now();
  info.wall_seconds = rep.wall_seconds;
  info.steps = rep.steps;
  info.peak_memory_bytes = peak_memory_bytes();
  writer.finish(sim, info);
  return rep;
}

}  // namespace clod
