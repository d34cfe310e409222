#pragma once
// Tooth profiles of the bionic opener (STUDY.md section 1): a polyline along the cricket's jaw,
// x along the jaw and y the height, in micrometres at jaw scale, with the marks that cut it into
// segments. The paper prints no coordinates, so the built-in profiles are parametric tooth rows
// whose defaults are our reading (docs/opener.md); every parameter can be overridden.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace clod::opener {

struct ProfilePoint {
  double x = 0.0;  ///< um at jaw scale, along the jaw
  double y = 0.0;  ///< um at jaw scale, height (teeth point to +y)
};

struct Profile {
  std::string name;
  std::string description;
  std::vector<ProfilePoint> points;  ///< um, in order along the jaw
  std::vector<double> marks;         ///< um, x of segment boundaries; none: a single segment
  std::vector<int> source_lines;     ///< line of each point in its file (0 when built in)

  double length() const;  ///< um, x of the last point minus x of the first
  double height() const;  ///< um, max y - min y (the tooth depth at jaw scale)
  /// The x ranges [a, b] of the segments: consecutive values of {first x, marks, last x}.
  std::vector<std::pair<double, double>> segment_ranges() const;
};

enum class FlankShape { cosine, triangle };

/// A built-in profile: `teeth` teeth of height `height` in a row at crest spacing `pitch`, with a
/// flat `land` at root level between neighbouring teeth and a flat `margin` before the first and
/// after the last. A tooth is `pitch - land` wide; its crest sits at `crest` (fraction of the
/// width) and its flanks follow `flank`. Length = 2 margin + teeth * pitch - land.
/// cosine flank, rising part: y = h (1 - cos(pi s)) / 2, s = 0..1 from root to crest (and the
/// mirror image falling), so crest and root have horizontal tangents; triangle: straight flanks.
struct ToothRowParams {
  int teeth = 3;
  double height = 8.0;  ///< um, crest above root
  double pitch = 16.0;  ///< um, crest-to-crest distance
  double land = 4.0;    ///< um, flat between two teeth (part of the pitch)
  double margin = 6.0;  ///< um, flat before the first and after the last tooth
  FlankShape flank = FlankShape::cosine;
  double crest = 0.5;          ///< crest position as a fraction of the tooth width (0.5: symmetric)
  int samples_per_tooth = 32;  ///< polyline points per tooth (flanks only; flats need none)
};

/// Command-line overrides of a built-in profile; unset fields keep the defaults.
struct ToothRowOverrides {
  std::optional<int> teeth;
  std::optional<double> height, pitch, land, margin, crest;
  std::optional<FlankShape> flank;
  std::optional<int> samples_per_tooth;
  bool any() const {
    return teeth || height || pitch || land || margin || crest || flank || samples_per_tooth;
  }
  void apply(ToothRowParams& p) const;
};

/// "original", "no1", "no2", "no3".
std::vector<std::string> builtin_profile_names();
bool is_builtin_profile(const std::string& name);
/// Defaults of a built-in profile; throws InputError (key "--profile") for an unknown name.
ToothRowParams builtin_params(const std::string& name);
std::string builtin_description(const std::string& name);

/// Builds a tooth row; throws InputError naming the option (e.g. "--pitch") for bad parameters.
Profile make_tooth_row(const std::string& name, const std::string& description,
                       const ToothRowParams& params);
Profile builtin_profile(const std::string& name, const ToothRowOverrides& overrides = {});

/// Reads a profile CSV (see docs/opener.md): columns x, y and optionally unit and mark; units in
/// the header (x_um, "x [mm]") or in the unit column, micrometres when none is given; '#'
/// starts a comment. Throws InputError with the file and line for bad content, an empty file or a
/// polyline that crosses itself.
Profile read_profile_csv(const std::string& path);
Profile parse_profile_csv(const std::string& text, const std::string& source);

/// The profile as CSV text with header "x_um,y_um,mark" (mark 1 on points at a segment mark).
std::string profile_csv(const Profile& profile);

/// Indices (i, j) of two segments of the polyline (segment i joins points i and i + 1) that
/// cross or overlap, other than neighbours meeting at their shared point.
std::optional<std::pair<std::size_t, std::size_t>> find_self_crossing(
    const std::vector<ProfilePoint>& points);

/// Checks at least two points, finite values, no repeated consecutive point and no self-crossing;
/// throws InputError naming `source` (and the lines when known).
void validate_profile(const Profile& profile, const std::string& source);

/// Whether x never decreases along the polyline and the two ends differ in x (what the disk
/// generator needs: the rim must be a function of the angle, vertical flanks allowed).
bool is_x_monotone(const Profile& profile);

/// The part of the polyline between x = a and x = b (a < b), ends interpolated; the pieces are
/// named "<name>_seg<k>".
std::vector<Profile> cut_profile(const Profile& profile,
                                 const std::vector<std::pair<double, double>>& ranges);

/// The profile run backwards (x -> x_first + x_last - x), for teeth facing the other way.
Profile mirrored(const Profile& profile);

std::string flank_name(FlankShape f);
/// Parses "cosine" or "triangle"; throws InputError with key "--flank".
FlankShape parse_flank(const std::string& text);

}  // namespace clod::opener
