#pragma once
// The runs of a calibration (study/calibrate/calibrate.hpp): each point of the parameters, at each
// replicate, is a case of the sweep's runner in DIR/cases/, named by the experiment and a digest
// of the point, so a rerun of the plan finds it finished.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "study/calibrate/calibrate_plan.hpp"
#include "study/sweep/sweep.hpp"

namespace clod::study {

/// Replicate statistics of one response at one point.
struct ResponseStats {
  int n = 0;
  double mean = 0.0;
  std::optional<double> sd, ci_lo, ci_hi;  ///< 95 %, need n >= 2
};
ResponseStats response_stats(const std::vector<double>& values);

struct PointResult {
  std::string stage;
  std::vector<double> x;                    ///< parameters, natural units
  std::vector<std::vector<double>> values;  ///< per target, per replicate
  std::vector<ResponseStats> stats;         ///< per target
  std::vector<std::string> cases;           ///< per replicate
};

/// sum_k w_k ((mean_k - t_k) / t_k)^2 (the absolute miss where t_k == 0).
double objective(const CalibrationPlan& plan, const PointResult& r);
/// The point meets target k: its 95 % interval holds the target (n >= 2), or its mean is
/// within the target's tolerance.
bool meets(const CalibrationTarget& t, const ResponseStats& s);

/// What the methods evaluate through: the runs of a plan (Evaluator), or a stand-in in tests.
class PointSource {
 public:
  virtual ~PointSource() = default;
  /// Every point at `replicates` seeds (first..first + replicates - 1), kept in history().
  std::vector<PointResult> evaluate(const std::vector<std::vector<double>>& points,
                                    const std::string& stage, int replicates, int first = 1) {
    std::vector<PointResult> out = run_points(points, stage, replicates, first);
    history_.insert(history_.end(), out.begin(), out.end());
    return out;
  }
  /// Every point evaluated so far, in order.
  const std::vector<PointResult>& history() const { return history_; }

 protected:
  virtual std::vector<PointResult> run_points(const std::vector<std::vector<double>>& points,
                                              const std::string& stage, int replicates,
                                              int first) = 0;

 private:
  std::vector<PointResult> history_;
};

/// The runs of a plan: each point at each replicate a case of the sweep's runner.
class Evaluator : public PointSource {
 public:
  Evaluator(const CalibrationPlan& plan, const CalibrateOptions& options, std::string dir);
  const std::string& dir() const { return dir_; }

 protected:
  /// Runs (or reuses) the points' cases; throws std::runtime_error when a run fails or lacks a
  /// target's figure.
  std::vector<PointResult> run_points(const std::vector<std::vector<double>>& points,
                                      const std::string& stage, int replicates, int first) override;

 private:
  /// The point's cases added to the plan (once each).
  PointResult add_point(const std::vector<double>& x, const std::string& stage, int replicates,
                        int first);
  /// Its responses from the finished case folders.
  void read_point(PointResult& r) const;
  void report(const PointResult& r, std::size_t number) const;  ///< one line on stderr

  const CalibrationPlan& plan_;
  SweepOptions sweep_;
  std::string dir_;
  bool quiet_ = false;
  SweepPlan all_;
  std::map<std::string, std::size_t> cases_;  ///< case name -> index in all_.cases
};

/// calibration.csv: one row per run (stage, case, replicate, the parameters, the responses).
void write_calibration_csv(const CalibrationPlan& plan, const Evaluator& ev);

/// calibration.svg: each target's response against the first parameter, every run a dot, the
/// target and its band, the estimate marked.
void write_calibration_figure(const CalibrationPlan& plan, const Evaluator& ev,
                              const std::vector<double>& estimate);

/// The plan as calibration.json's "plan".
nlohmann::ordered_json plan_json(const CalibrationPlan& plan);
nlohmann::ordered_json point_json(const CalibrationPlan& plan, const PointResult& r);

/// bisection / brent on the one parameter: fills `out` and returns whether the target was met.
bool solve_one_parameter(const CalibrationPlan& plan, PointSource& ev, nlohmann::ordered_json& out);
/// The response-surface procedure: fills `out` and returns whether the confirmation met the
/// targets.
bool solve_response_surface(const CalibrationPlan& plan, PointSource& ev,
                            nlohmann::ordered_json& out);

}  // namespace clod::study
