#pragma once
// The keys of one virtual experiment (docs/experiments.md): one registration table per
// experiment, each row a key with its default, unit, admissible range and meaning. `--set KEY=V`
// changes a value; the table is written to experiment.json, so a results folder says every
// number that made it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace clod::study {

struct ParamDef {
  std::string key;
  double value = 0.0;  ///< default, in `unit`
  std::string unit;
  std::string help;
  double min = -1e300;  ///< admissible range, inclusive
  double max = 1e300;
  bool ours = false;  ///< the default is our reading of the paper (STUDY.md), not its value
  /// A key that takes a word (`soil_model: jkr | eepa`): its value is the word's index, `--set`
  /// takes the word (or its index) and experiment.json writes the word. Empty: a number.
  std::vector<std::string> words = {};
};

class Params {
 public:
  Params(std::string experiment, std::vector<ParamDef> defs);

  /// Sets `key` from text (a number); false when the table has no such key. Throws InputError
  /// (key "--set KEY") for a value that is not a number or lies outside the key's range.
  bool set(const std::string& key, const std::string& text);
  /// Changes a default (a value derived from another option, e.g. rpm from --speed); a value
  /// given with --set wins.
  void set_default(const std::string& key, double value);
  double operator[](const std::string& key) const;
  /// The word of a word-valued key (ParamDef::words).
  const std::string& word(const std::string& key) const;
  bool given(const std::string& key) const;
  /// The nearest key to `key`, for "did you mean".
  std::string nearest(const std::string& key) const;
  const std::vector<ParamDef>& defs() const { return defs_; }
  /// {key: value} of every key, in table order.
  nlohmann::ordered_json values() const;

 private:
  std::size_t index(const std::string& key) const;
  bool set_word(std::size_t k, const std::string& text);
  std::string experiment_;
  std::vector<ParamDef> defs_;
  std::vector<bool> given_;
};

/// Throws the InputError of a bad experiment option: "--set KEY: message" (no file, no line).
[[noreturn]] void option_error(const std::string& key, const std::string& message);

}  // namespace clod::study
