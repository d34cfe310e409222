#include "io/run_driver.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "io/results.hpp"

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

}  // namespace

RunReport run_to_end(Simulation& sim, const RunOptions& opt) {
  const Scenario& sc = sim.scenario();
  const double dt = sim.dt();
  const std::int64_t total = std::max<std::int64_t>(1, std::llround(sc.simulation.duration / dt));
  const double ts_every = sc.output.timeseries_every > 0.0 ? sc.output.timeseries_every
                                                           : sc.simulation.duration / 100.0;
  const std::int64_t sample_every = every_steps(ts_every, dt);
  const std::int64_t vtk_every = every_steps(sc.output.vtk_every, dt);

  RunInfo info;
  info.command_line = opt.command_line;
  info.threads = omp_get_max_threads();
  info.started = utc_now();
  ResultsWriter writer(opt.out_dir, sim, info);
  writer.sample(sim);
  if (vtk_every > 0) {
    writer.vtk_frame(sim);
  }

  Progress progress(opt.quiet, opt.progress_after);
  progress.set_first_step(sim.step_count());
  const double start = omp_get_wtime();
  const std::int64_t first = sim.step_count();
  while (sim.step_count() < total) {
    sim.step();
    if (opt.on_step) {
      opt.on_step(sim);
    }
    const std::int64_t s = sim.step_count();
    const bool last = s == total;
    if ((sample_every > 0 && s % sample_every == 0) || last) {
      writer.sample(sim);
    }
    if (vtk_every > 0 && (s % vtk_every == 0 || last)) {
      writer.vtk_frame(sim);
    }
    if ((s & 63) == 0 || last) {
      progress.update(sim, total, start, last);
    }
  }
  RunReport rep;
  rep.wall_seconds = omp_get_wtime() - start;
  rep.steps = sim.step_count() - first;
  rep.body_steps_per_second = rep.wall_seconds > 0
                                  ? static_cast<double>(sim.bodies().size()) *
                                        static_cast<double>(rep.steps) / rep.wall_seconds
                                  : 0.0;
  info.finished = utc_now();
  info.wall_seconds = rep.wall_seconds;
  info.steps = rep.steps;
  info.peak_memory_bytes = peak_memory_bytes();
  writer.finish(sim, info);
  return rep;
}

}  // namespace clod
