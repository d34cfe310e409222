#pragma once
// Field-trial analysis of sowing depths: one sample of depths per opener structure, summarised,
// fitted with a Gaussian and compared with a baseline structure (issue 8, docs/field.md).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stats/descriptive.hpp"
#include "stats/gaussian_fit.hpp"
#include "stats/histogram.hpp"
#include "stats/variance_tests.hpp"

namespace clod::stats {

/// Which CSV columns hold what. Other columns are ignored.
struct DepthColumns {
  std::string structure = "structure";  ///< name of the opener structure (text)
  std::string depth = "depth_mm";       ///< sowing depth [mm]
};

/// Depths grouped by structure, in the order in which each structure first appears in the file.
struct DepthTable {
  std::string source;                       ///< file name used in messages
  std::vector<std::string> structures;      ///< structure names
  std::vector<std::vector<double>> depths;  ///< depths per structure [mm]
  std::vector<int> first_line;              ///< line of each structure's first row (1-based)
  std::size_t rows = 0;                     ///< data rows read
  std::size_t bytes = 0;                    ///< size of the input [bytes]
  std::uint64_t fnv1a64 = 0;                ///< FNV-1a 64-bit digest of the input bytes
};

/// Minimum number of depths per structure: a standard deviation with at least 2 degrees of freedom.
inline constexpr std::size_t kMinDepthsPerStructure = 3;

/// Parses CSV text: '#' comment lines and blank lines are skipped, the first other line is the
/// header, fields are separated by ',' (or by ';' or a tab when the header holds no comma) and may
/// be double-quoted. Throws clod::InputError (file = source, line, key = column) for a missing
/// column, a short row, an empty structure name, a depth that is not a finite number >= 0, no data
/// rows, or a structure with fewer than kMinDepthsPerStructure depths.
DepthTable parse_depth_csv(std::string_view text, const std::string& source,
                           const DepthColumns& columns);

/// Reads and parses a file (throws clod::InputError when it cannot be read).
DepthTable read_depth_csv(const std::string& path, const DepthColumns& columns);

/// Settings of the analysis. Depths in mm.
struct FieldOptions {
  std::optional<std::string>
      baseline;  ///< reference structure; none: "original" if present, else the first
  std::optional<double> target_depth;  ///< intended sowing depth [mm]; none: no qualified rate
  double tolerance = 10.0;             ///< half-width of the qualified band around the target [mm]
  double confidence = 0.95;            ///< level of the confidence intervals [-]
  double alpha = 0.05;                 ///< significance level of the spread verdict [-]
  double bin_width = 0.0;      ///< histogram bin width [mm]; 0: Freedman-Diaconis per structure
  std::size_t min_bins = 5;    ///< fewest bins of an automatic histogram [-]
  std::size_t empty_bins = 2;  ///< empty bins added below and above the data (pad_empty_bins) [-]
  FitWeights fit_weights = FitWeights::poisson;  ///< weighting of the Gaussian fit to the counts
};

/// Everything reported for one structure.
struct StructureResult {
  std::string name;             ///< structure name as in the file
  std::vector<double> depths;   ///< the sample [mm]
  Descriptive summary;          ///< n, mean, sd, CV, min, max, range, median [mm]
  Interval mean_ci;             ///< Student-t interval of the mean [mm]
  Interval sd_ci;               ///< chi-square interval of the standard deviation [mm]
  double stability = 0.0;       ///< stability coefficient 1 - CV [-]
  double qualified_rate = 0.0;  ///< share within target +- tolerance [-]; NaN without target
  Histogram histogram;          ///< the binned depths [mm, counts]
  GaussianFit fit;              ///< Gaussian fitted to the histogram (amplitude in counts)
};

/// How the spread of a structure compares with the baseline's, judged by Brown-Forsythe at alpha.
enum class SpreadVerdict { smaller, larger, not_significant, undetermined };

/// "smaller", "larger", "not significant", "undetermined".
const char* to_string(SpreadVerdict v);

/// One structure against the baseline. Changes are (x - x_baseline) / |x_baseline| * 100 [%],
/// NaN when the baseline value is 0 or either value is undefined.
struct Comparison {
  std::size_t structure = 0;      ///< index into FieldAnalysis::structures
  double mean_change = 0.0;       ///< [%]
  double sd_change = 0.0;         ///< [%]
  double cv_change = 0.0;         ///< [%]
  double range_change = 0.0;      ///< [%]
  double stability_change = 0.0;  ///< change of 1 - CV [%]
  double qualified_change = 0.0;  ///< change of the qualified rate [%]
  double variance_ratio = 0.0;    ///< s^2 / s_baseline^2 [-]
  FTestResult levene;             ///< Levene (mean-centred), two groups
  FTestResult brown_forsythe;     ///< Brown-Forsythe (median-centred), two groups
  SpreadVerdict spread = SpreadVerdict::undetermined;  ///< from brown_forsythe.p_value and alpha
};

/// The whole analysis.
struct FieldAnalysis {
  std::string source;                       ///< input file name, for the reports
  FieldOptions options;                     ///< as given
  std::vector<StructureResult> structures;  ///< in file order
  std::size_t baseline = 0;                 ///< index of the baseline structure (the one used)
  std::vector<Comparison> comparisons;      ///< every other structure against the baseline
  std::optional<FTestResult> levene_all;    ///< all structures at once (k >= 2)
  std::optional<FTestResult> brown_forsythe_all;  ///< all structures at once (k >= 2)
  std::optional<FTestResult> anova_all;           ///< one-way ANOVA of the means (k >= 2)
};

/// (x - base) / |base| * 100, NaN when base == 0 or either value is NaN.
double percent_change(double x, double base);

/// Validates the options (throws clod::InputError with key = the option, file = table.source for
/// an unknown baseline) and computes every result.
FieldAnalysis analyse_field(const DepthTable& table, const FieldOptions& options);

}  // namespace clod::stats
