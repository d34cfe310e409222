#pragma once
// The simulation results Jiang et al. (2024) printed (STUDY.md section 6), for comparison with our
// runs in `clod report`: never used to tune anything.
#include <optional>
#include <span>
#include <string_view>

namespace clod::study {

/// One mean the paper printed for one design of one experiment (and speed).
struct PaperValue {
  std::string_view experiment;  ///< soil-cutting, soil-seeding, straw-cutting, straw-seeding
  std::string_view profile;     ///< original, no1, no2, no3
  double magnification;         ///< 500, 1000 or 2000; 0 for the original (no profile)
  /// False where the paper names no magnification for this value: ours is then a reading (the
  /// magnification the same sentence gives for No. 1, see docs/report.md).
  bool magnification_printed;
  double speed_kmh;       ///< [km/h] 1, 3 or 5; 0 for the cutting tests (no rotation)
  double mean;            ///< [N] (peak force) or [%] (bonds broken)
  double error;           ///< the paper's "+-" in the unit of `mean`; NaN where none was printed
  std::string_view unit;  ///< "N" or "%"
};

/// Every value of STUDY.md section 6, simulation part (the field trial is `clod field`'s).
std::span<const PaperValue> paper_values();

/// The paper's value for a design, or nullptr where it printed none. The original matches any
/// magnification (it has no profile to magnify); `speed_kmh` is empty for the cutting tests.
const PaperValue* find_paper_value(std::string_view experiment, std::string_view profile,
                                   double magnification, std::optional<double> speed_kmh);

/// The figure of the paper that shows an experiment's results, e.g. "Figure 13"; empty for an
/// experiment the paper has no figure of. Our reading of the numbering (docs/report.md).
std::string_view paper_figure(std::string_view experiment);

}  // namespace clod::study
