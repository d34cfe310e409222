#pragma once
// Options shared by `clod profile show` and `clod opener`: which profile (a built-in name or a
// profile CSV), which of its segments, and overrides of the built-in tooth rows (micrometres at
// jaw scale).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "opener/profile.hpp"

namespace clod::cli {

struct ToothOptions {
  int teeth = 0, samples_per_tooth = 0;
  double height = 0.0, pitch = 0.0, land = 0.0, margin = 0.0, crest = 0.0;
  std::string flank;
  CLI::Option *o_teeth = nullptr, *o_samples = nullptr, *o_height = nullptr, *o_pitch = nullptr,
              *o_land = nullptr, *o_margin = nullptr, *o_crest = nullptr, *o_flank = nullptr;
};

inline void add_tooth_options(CLI::App* cmd, ToothOptions& t) {
  const std::string g = "Tooth row (built-in profiles; um at jaw scale)";
  t.o_teeth = cmd->add_option("--teeth", t.teeth, "Number of teeth")->group(g);
  t.o_height = cmd->add_option("--tooth-height", t.height, "Crest above root, um")->group(g);
  t.o_pitch = cmd->add_option("--pitch", t.pitch, "Crest-to-crest distance, um")->group(g);
  t.o_land = cmd->add_option("--land", t.land, "Flat between two teeth, um")->group(g);
  t.o_margin = cmd->add_option("--margin", t.margin, "Flat before and after the row, um")->group(g);
  t.o_flank = cmd->add_option("--flank", t.flank, "Flank shape: cosine or triangle")->group(g);
  t.o_crest = cmd->add_option("--crest", t.crest, "Crest position in the tooth, 0..1")->group(g);
  t.o_samples =
      cmd->add_option("--samples-per-tooth", t.samples_per_tooth, "Polyline points per tooth")
          ->group(g);
}

inline opener::ToothRowOverrides overrides_of(const ToothOptions& t) {
  opener::ToothRowOverrides o;
  if (t.o_teeth->count()) {
    o.teeth = t.teeth;
  }
  if (t.o_samples->count()) {
    o.samples_per_tooth = t.samples_per_tooth;
  }
  if (t.o_height->count()) {
    o.height = t.height;
  }
  if (t.o_pitch->count()) {
    o.pitch = t.pitch;
  }
  if (t.o_land->count()) {
    o.land = t.land;
  }
  if (t.o_margin->count()) {
    o.margin = t.margin;
  }
  if (t.o_crest->count()) {
    o.crest = t.crest;
  }
  if (t.o_flank->count()) {
    o.flank = opener::parse_flank(t.flank);
  }
  return o;
}

/// A built-in profile (with overrides) or a profile CSV; `segment` 1..n picks one segment of a
/// profile with marks, 0 keeps it whole.
inline opener::Profile load_profile(const std::string& spec, const ToothOptions& t, int segment) {
  opener::Profile prof;
  const opener::ToothRowOverrides o = overrides_of(t);
  if (opener::is_builtin_profile(spec)) {
    prof = opener::builtin_profile(spec, o);
  } else if (std::filesystem::exists(spec)) {
    if (o.any()) {
      throw InputError(SourceLocation{}, "--profile",
                       "tooth-row options (--teeth, --pitch, ...) apply to built-in profiles only");
    }
    prof = opener::read_profile_csv(spec);
  } else {
    opener::builtin_params(spec);  // throws the "unknown profile" error
  }
  if (segment != 0) {
    const auto ranges = prof.segment_ranges();
    if (segment < 0 || segment > static_cast<int>(ranges.size())) {
      throw InputError(SourceLocation{}, "--segment",
                       fmt::format("profile '{}' has {} segment(s); pick 1 to {}", prof.name,
                                   ranges.size(), ranges.size()));
    }
    prof = opener::cut_profile(prof, {ranges[static_cast<std::size_t>(segment - 1)]}).front();
  }
  return prof;
}

}  // namespace clod::cli
