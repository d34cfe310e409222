// The pass over a YAML text's parser events that finds what yaml-cpp's tree does not keep (see
// io/yaml_keys.hpp). Used by io/yaml_reader.cpp for a file and for each --set value.
#include "io/yaml_keys.hpp"

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <map>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace clod {

std::string join_path(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

namespace {

/// The parser's events of one text, with the key path of each node (yaml_keys.hpp).
class KeyChecker : public YAML::EventHandler {
 public:
  /// `file` names the text in messages; `prefix` is the key path of the text's root (an override's
  /// key); with `lines` false (an override's value) no line is given.
  KeyChecker(std::string file, std::string prefix, bool lines)
      : file_(std::move(file)), prefix_(std::move(prefix)), lines_(lines) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      fail(mark, prefix_, "a second YAML document ('---'): only one can be read");
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr, "nothing"); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr, "an alias"); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, &value, "");
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Frame f;
    f.path = node(mark, nullptr, "a list");
    stack_.push_back(std::move(f));
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Frame f;
    f.map = true;
    f.path = node(mark, nullptr, "a map");
    stack_.push_back(std::move(f));
  }
  void OnMapEnd() override { stack_.pop_back(); }

  /// Throws the InputError of a problem at `mark`.
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& message) const {
    SourceLocation where{file_, 0, 0};
    if (lines_ && mark.line >= 0) {
      where.line = mark.line + 1;
      where.column = mark.column + 1;
    }
    throw InputError(where, path, message);
  }

 private:
  struct Frame {
    bool map = false;
    bool expecting_key = true;  ///< maps: the next node is a key
    std::string path;
    std::string key;        ///< maps: the key of the value that comes next
    std::size_t index = 0;  ///< lists: the index of the next item
    std::map<std::string, YAML::Mark> keys;
  };

  /// A node begins; returns its key path. `scalar` is its text, or null for anything else
  /// (`what` says what it is).
  std::string node(const YAML::Mark& mark, const std::string* scalar, const char* what) {
    if (stack_.empty()) {
      return prefix_;
    }
    Frame& top = stack_.back();
    if (!top.map) {
      return join_path(top.path, std::to_string(top.index++));
    }
    if (!top.expecting_key) {
      top.expecting_key = true;
      return join_path(top.path, top.key);
    }
    if (scalar == nullptr) {
      fail(mark, top.path, fmt::format("a key must be a name, got {}", what));
    }
    const auto [it, fresh] = top.keys.emplace(*scalar, mark);
    if (!fresh) {
      const YAML::Mark& first = it->second;
      fail(mark, join_path(top.path, *scalar),
           first.line == mark.line
               ? fmt::format("this key is given twice in one map, on line {} at columns {} and {}",
                             mark.line + 1, first.column + 1, mark.column + 1)
               : fmt::format("this key is given twice in one map, on lines {} and {}",
                             first.line + 1, mark.line + 1));
    }
    top.key = *scalar;
    top.expecting_key = false;
    return join_path(top.path, *scalar);
  }

  std::string file_;
  std::string prefix_;
  bool lines_;
  int documents_ = 0;
  std::vector<Frame> stack_;
};

}  // namespace

void check_yaml_keys(const std::string& text, const std::string& file, const std::string& prefix,
                     bool lines) {
  KeyChecker checker(file, prefix, lines);
  std::istringstream in(text);
  try {
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(checker)) {
    }
  } catch (const YAML::Exception& e) {  // in a later document: YAML::Load reads only the first
    checker.fail(e.mark, "", fmt::format("YAML syntax error: {}", e.msg));
  }
}

}  // namespace clod
