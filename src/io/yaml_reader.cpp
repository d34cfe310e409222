#include "io/yaml_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/parse.hpp"
#include "io/yaml_keys.hpp"

namespace clod {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    prev[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_key(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Close enough to be a typo: at most a third of the longer word, and at least one letter.
  const std::size_t limit = std::max<std::size_t>(2, std::max(key.size(), best.size()) / 3);
  return best_d <= limit ? best : std::string();
}

namespace {

std::string describe(const YAML::Node& n) {
  if (!n || n.IsNull()) {
    return "nothing";
  }
  if (n.IsScalar()) {
    return fmt::format("'{}'", n.Scalar());
  }
  if (n.IsSequence()) {
    return "a list";
  }
  return "a map";
}

}  // namespace

SourceLocation YamlDocument::location_of(const YAML::Node& node, const std::string& path) const {
  for (const std::string& o : overridden_) {
    if (path == o || path.rfind(o + ".", 0) == 0) {
      return SourceLocation{"--set " + o, 0, 0};
    }
  }
  if (const auto c = created_.find(path); c != created_.end()) {
    return SourceLocation{"--set " + c->second, 0, 0};
  }
  SourceLocation loc{file_, 0, 0};
  if (node) {
    const YAML::Mark m = node.Mark();
    if (m.line >= 0) {
      loc.line = m.line + 1;
      loc.column = m.column + 1;
    }
  }
  return loc;
}

SourceLocation YamlValue::where() const { return doc_->location_of(node_, path_); }

void YamlValue::fail(const std::string& message) const {
  throw InputError(where(), path_, message);
}

void YamlValue::expect_map(std::initializer_list<const char*> allowed) const {
  std::vector<std::string> keys;
  for (const char* k : allowed) {
    keys.emplace_back(k);
  }
  expect_map(keys);
}

void YamlValue::expect_map(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) {
    fail(fmt::format("expected a map, got {}", describe(node_)));
  }
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) {
      continue;
    }
    const std::string near = nearest_key(key, allowed);
    const std::string path = join_path(path_, key);
    std::string msg = "unknown key";
    if (!near.empty()) {
      msg += fmt::format("; did you mean '{}'?", near);
    } else {
      std::string list;
      for (const auto& a : allowed) {
        list += (list.empty() ? "" : ", ") + a;
      }
      msg += fmt::format(" (valid here: {})", list);
    }
    throw InputError(doc_->location_of(kv.first, path), path, msg);
  }
}

YamlValue YamlValue::operator[](const std::string& key) const {
  auto v = optional(key);
  if (!v) {
    fail(fmt::format("missing required key '{}'", key));
  }
  return *v;
}

std::optional<YamlValue> YamlValue::optional(const std::string& key) const {
  if (!node_.IsMap()) {
    fail(fmt::format("expected a map, got {}", describe(node_)));
  }
  YAML::Node child = node_[key];
  if (!child) {
    return std::nullopt;
  }
  YamlValue v(*doc_, child, join_path(path_, key));
  doc_->locations()[v.path()] = v.where();
  return v;
}

std::vector<YamlValue> YamlValue::items() const {
  if (!node_.IsSequence()) {
    fail(fmt::format("expected a list, got {}", describe(node_)));
  }
  std::vector<YamlValue> out;
  std::size_t k = 0;
  for (const auto& child : node_) {
    out.emplace_back(*doc_, child, join_path(path_, std::to_string(k++)));
    doc_->locations()[out.back().path()] = out.back().where();
  }
  return out;
}

std::vector<std::pair<std::string, YamlValue>> YamlValue::entries() const {
  if (!node_.IsMap()) {
    fail(fmt::format("expected a map, got {}", describe(node_)));
  }
  std::vector<std::pair<std::string, YamlValue>> out;
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    out.emplace_back(key, YamlValue(*doc_, kv.second, join_path(path_, key)));
    doc_->locations()[out.back().second.path()] =
        doc_->location_of(kv.first, out.back().second.path());
  }
  return out;
}

double YamlValue::as_double() const {
  if (!node_.IsScalar()) {
    fail(fmt::format("expected a number, got {}", describe(node_)));
  }
  const std::string& s = node_.Scalar();
  double value = 0.0;
  if (!parse_finite(s, value)) {
    fail(fmt::format("expected a number, got '{}'", s));
  }
  return value;
}

std::int64_t YamlValue::as_int() const {
  const double v = as_double();
  if (v != std::floor(v) || std::fabs(v) > 9.0e15) {
    fail(fmt::format("expected a whole number, got '{}'", node_.Scalar()));
  }
  return static_cast<std::int64_t>(v);
}

bool YamlValue::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true" || s == "True" || s == "yes" || s == "on") {
      return true;
    }
    if (s == "false" || s == "False" || s == "no" || s == "off") {
      return false;
    }
  }
  fail(fmt::format("expected true or false, got {}", describe(node_)));
}

std::string YamlValue::as_string() const {
  if (!node_.IsScalar()) {
    fail(fmt::format("expected a name, got {}", describe(node_)));
  }
  return node_.Scalar();
}

Vec3 YamlValue::as_vec3() const {
  if (!node_.IsSequence() || node_.size() != 3) {
    fail(fmt::format("expected a list of three numbers [x, y, z], got {}", describe(node_)));
  }
  const auto v = items();
  return {v[0].as_double(), v[1].as_double(), v[2].as_double()};
}

double given_nonzero(const YamlValue& v, const std::string& key, const std::string& message) {
  const auto x = v.optional(key);
  const double value = x ? x->as_double() : 0.0;
  if (x && value == 0.0) {
    x->fail(message);
  }
  return value;
}

int clamped_int(const YamlValue& v, std::int64_t least, std::int64_t most) {
  return static_cast<int>(std::clamp<std::int64_t>(v.as_int(), least - 1, most + 1));
}

double YamlValue::get_double(const std::string& key, double fallback) const {
  auto v = optional(key);
  return v ? v->as_double() : fallback;
}
bool YamlValue::get_bool(const std::string& key, bool fallback) const {
  auto v = optional(key);
  return v ? v->as_bool() : fallback;
}
std::string YamlValue::get_string(const std::string& key, const std::string& fallback) const {
  auto v = optional(key);
  return v ? v->as_string() : fallback;
}
Vec3 YamlValue::get_vec3(const std::string& key, const Vec3& fallback) const {
  auto v = optional(key);
  return v ? v->as_vec3() : fallback;
}

YamlDocument YamlDocument::load_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) {
    throw InputError(SourceLocation{file, 0, 0}, "", "cannot open the scenario file");
  }
  std::stringstream text;
  text << in.rdbuf();
  return load_string(text.str(), file);
}

YamlDocument YamlDocument::load_string(const std::string& text, const std::string& name) {
  YamlDocument doc;
  doc.file_ = name;
  try {
    doc.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{name, e.mark.line + 1, e.mark.column + 1}, "",
                     fmt::format("YAML syntax error: {}", e.msg));
  }
  check_yaml_keys(text, name, "", true);
  if (!doc.root_ || doc.root_.IsNull()) {
    doc.root_ = YAML::Node(YAML::NodeType::Map);
  }
  return doc;
}

void YamlDocument::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  const SourceLocation here{"--set " + assignment, 0, 0};
  if (eq == std::string::npos || eq == 0) {
    throw InputError(here, "", "expected KEY=VALUE, e.g. simulation.duration=0.02");
  }
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(here, key, fmt::format("cannot read the value: {}", e.msg));
  }
  check_yaml_keys(assignment.substr(eq + 1), here.file, key, false);
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) {
    parts.push_back(part);
  }
  if (!root_.IsMap()) {
    throw InputError(here, key, "the scenario is not a map");
  }
  // Walk with the node handles' reference semantics; yaml-cpp's operator[] on a map creates keys.
  std::vector<YAML::Node> chain{root_};
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node cur = chain.back();
    if (cur.IsSequence()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(parts[k]);
      } catch (const std::exception&) {
        throw InputError(here, key, fmt::format("'{}' indexes a list: use a number", parts[k]));
      }
      if (idx >= cur.size()) {
        throw InputError(here, key, fmt::format("index {} is past the end of the list", idx));
      }
      chain.push_back(cur[idx]);
    } else if (cur.IsScalar()) {
      throw InputError(here, key,
                       fmt::format("'{}' is a value: it has no keys below it", parts[k - 1]));
    } else {
      if (!cur[parts[k]]) {
        cur[parts[k]] = YAML::Node(YAML::NodeType::Map);
        std::string created;
        for (std::size_t p = 0; p <= k; ++p) {
          created += (p ? "." : "") + parts[p];
        }
        created_.emplace(created, key);
      }
      chain.push_back(cur[parts[k]]);
    }
  }
  YAML::Node last = chain.back();
  if (last.IsScalar()) {
    throw InputError(here, key,
                     fmt::format("'{}' is a value: it has no keys below it",
                                 parts.size() >= 2 ? parts[parts.size() - 2] : key));
  }
  if (last.IsSequence()) {
    std::size_t idx = 0;
    try {
      idx = std::stoul(parts.back());
    } catch (const std::exception&) {
      throw InputError(here, key, "this key indexes a list: use a number");
    }
    if (idx >= last.size()) {
      throw InputError(here, key, "index past the end of the list");
    }
    last[idx] = value;
  } else {
    last[parts.back()] = value;
  }
  overridden_.insert(key);
}

std::string YamlDocument::resolved_text() const {
  YAML::Emitter out;
  out << root_;
  return out.c_str();
}

std::string YamlDocument::resolved_text_without(const std::vector<std::string>& paths) const {
  YAML::Node copy = YAML::Clone(root_);
  for (const std::string& path : paths) {
    const auto dot = path.rfind('.');
    YAML::Node parent = copy;
    std::size_t at = 0;
    bool found = true;
    while (dot != std::string::npos && at < dot) {
      const auto next = std::min(path.find('.', at), dot);
      const std::string key = path.substr(at, next - at);
      if (!parent.IsMap() || !parent[key]) {
        found = false;
        break;
      }
      parent.reset(parent[key]);
      at = next + 1;
    }
    const std::string leaf = dot == std::string::npos ? path : path.substr(dot + 1);
    if (found && parent.IsMap() && parent[leaf]) {
      parent.remove(leaf);
    }
  }
  YAML::Emitter out;
  out << copy;
  return out.c_str();
}

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

}  // namespace clod
