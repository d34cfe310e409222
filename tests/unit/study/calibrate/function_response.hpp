#pragma once
// A stand-in for a calibration's runs (study/calibrate/calibrate_runs.hpp, PointSource) whose
// response is a known function of the point and the seed: the methods are tested on answers known
// exactly.
#include <fmt/format.h>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "study/calibrate/calibrate_runs.hpp"

namespace clod::study::test {

class FunctionResponse : public PointSource {
 public:
  using Response = std::function<double(const std::vector<double>& x, int seed)>;
  explicit FunctionResponse(Response response) : response_(std::move(response)) {}

 protected:
  std::vector<PointResult> run_points(const std::vector<std::vector<double>>& points,
                                      const std::string& stage, int replicates,
                                      int first) override {
    std::vector<PointResult> out;
    for (const std::vector<double>& x : points) {
      PointResult r;
      r.stage = stage;
      r.x = x;
      r.values.assign(1, {});
      for (int seed = first; seed < first + replicates; ++seed) {
        r.values[0].push_back(response_(x, seed));
        r.cases.push_back(fmt::format("r{}", seed));
      }
      r.stats.push_back(response_stats(r.values[0]));
      out.push_back(r);
    }
    return out;
  }

 private:
  Response response_;
};

}  // namespace clod::study::test
