#pragma once
// Checked access to a YAML tree: every read knows its dotted key path and its line, unknown keys
// are errors with the nearest valid key suggested, and wrong types say what was expected.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/vec3.hpp"

namespace clod {

/// The edit distance between two keys (Levenshtein), for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
/// The candidate nearest to `key`, or "" when none is reasonably close.
std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates);

class YamlDocument;

/// A node with its dotted path (e.g. "interactions.0.friction").
class YamlValue {
 public:
  YamlValue(const YamlDocument& doc, const YAML::Node& node, std::string path)
      : doc_(&doc), node_(node), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }
  const YamlDocument& document() const { return *doc_; }
  SourceLocation where() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }

  /// Requires a map whose keys are all in `allowed`.
  void expect_map(std::initializer_list<const char*> allowed) const;
  void expect_map(const std::vector<std::string>& allowed) const;
  YamlValue operator[](const std::string& key) const;  ///< fails when absent
  std::optional<YamlValue> optional(const std::string& key) const;
  std::vector<YamlValue> items() const;                            ///< elements of a sequence
  std::vector<std::pair<std::string, YamlValue>> entries() const;  ///< a map in file order

  double as_double() const;
  std::int64_t as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  Vec3 as_vec3() const;

  double get_double(const std::string& key, double fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  Vec3 get_vec3(const std::string& key, const Vec3& fallback) const;

 private:
  const YamlDocument* doc_;
  YAML::Node node_;
  std::string path_;
};

/// A loaded file plus the `--set KEY=VALUE` overrides applied to it.
class YamlDocument {
 public:
  /// Loads `file`; throws InputError on a syntax error (with its line).
  static YamlDocument load_file(const std::string& file);
  static YamlDocument load_string(const std::string& text, const std::string& name);

  /// Applies "a.b.c=value" (value parsed as YAML); sequences are indexed by number.
  void apply_override(const std::string& assignment);

  YamlValue root() const { return YamlValue(*this, root_, ""); }
  const std::string& file() const { return file_; }
  /// The tree as YAML text after overrides (what the digest is taken of).
  std::string resolved_text() const;
  /// The same without the keys at the given dotted paths (those that are maps' keys).
  std::string resolved_text_without(const std::vector<std::string>& paths) const;
  SourceLocation location_of(const YAML::Node& node, const std::string& path) const;
  /// Every key path read so far and where it stood.
  std::map<std::string, SourceLocation>& locations() const { return locations_; }

 private:
  std::string file_;
  YAML::Node root_;
  std::set<std::string> overridden_;
  /// Maps that an override created (they are in no file): path -> the override's key.
  std::map<std::string, std::string> created_;
  mutable std::map<std::string, SourceLocation> locations_;
};

/// A whole number read into an int: one outside int's range is kept just outside [least, most],
/// so that model/validate's range check still sees it (instead of a wrapped value).
int clamped_int(const YamlValue& v, std::int64_t least, std::int64_t most);

/// An optional number whose 0 in the model means "not given" (derived, no limit): 0 when the key
/// is absent; a file that names the key gives a value, so an explicit 0 fails with `message`.
double given_nonzero(const YamlValue& v, const std::string& key, const std::string& message);

/// 64-bit FNV-1a digest as 16 hex digits.
std::string fnv1a_hex(const std::string& text);

}  // namespace clod
