#include "study/build/params.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "io/yaml_reader.hpp"

namespace clod::study {

void option_error(const std::string& key, const std::string& message) {
  throw InputError(SourceLocation{"command line", 0, 0}, key, message);
}

Params::Params(std::string experiment, std::vector<ParamDef> defs)
    : experiment_(std::move(experiment)), defs_(std::move(defs)), given_(defs_.size(), false) {}

std::size_t Params::index(const std::string& key) const {
  for (std::size_t k = 0; k < defs_.size(); ++k) {
    if (defs_[k].key == key) {
      return k;
    }
  }
  return defs_.size();
}

bool Params::set(const std::string& key, const std::string& text) {
  const std::size_t k = index(key);
  if (k == defs_.size()) {
    return false;
  }
  const ParamDef& d = defs_[k];
  if (!d.words.empty()) {
    return set_word(k, text);
  }
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    option_error("--set " + key, fmt::format("expected a number ({}), got '{}'",
                                             defs_[k].unit.empty() ? "-" : defs_[k].unit, text));
  }
  if (v < d.min || v > d.max) {
    option_error("--set " + key, fmt::format("{} {} lies outside [{:g}, {:g}] ({})", v, d.unit,
                                             d.min, d.max, d.help));
  }
  defs_[k].value = v;
  given_[k] = true;
  return true;
}

bool Params::set_word(std::size_t k, const std::string& text) {
  const std::vector<std::string>& w = defs_[k].words;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (text == w[i] || text == std::to_string(i)) {
      defs_[k].value = static_cast<double>(i);
      given_[k] = true;
      return true;
    }
  }
  option_error("--set " + defs_[k].key,
               fmt::format("'{}' is not one of {} ({})", text, fmt::join(w, ", "), defs_[k].help));
}

void Params::set_default(const std::string& key, double value) {
  const std::size_t k = index(key);
  if (k < defs_.size() && !given_[k]) {
    defs_[k].value = value;
  }
}

double Params::operator[](const std::string& key) const {
  const std::size_t k = index(key);
  if (k == defs_.size()) {
    throw std::logic_error("experiment " + experiment_ + " has no key " + key);
  }
  return defs_[k].value;
}

const std::string& Params::word(const std::string& key) const {
  const std::size_t k = index(key);
  if (k == defs_.size() || defs_[k].words.empty()) {
    throw std::logic_error("experiment " + experiment_ + " has no word key " + key);
  }
  return defs_[k].words.at(static_cast<std::size_t>(defs_[k].value));
}

bool Params::given(const std::string& key) const {
  const std::size_t k = index(key);
  return k < defs_.size() && given_[k];
}

std::string Params::nearest(const std::string& key) const {
  std::vector<std::string> keys;
  keys.reserve(defs_.size());
  for (const ParamDef& d : defs_) {
    keys.push_back(d.key);
  }
  return nearest_key(key, keys);
}

nlohmann::ordered_json Params::values() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const ParamDef& d : defs_) {
    if (d.words.empty()) {
      j[d.key] = d.value;
    } else {
      j[d.key] = d.words.at(static_cast<std::size_t>(d.value));
    }
  }
  return j;
}

}  // namespace clod::study
