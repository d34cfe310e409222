#pragma once
// What yaml-cpp's tree does not keep: it takes the first of a key given twice in one map, accepts
// a key that is a list, a map or an alias (which no reader can name), and loads only the first of
// several documents. check_yaml_keys finds each of these in the text and names where it is.
#include <string>

namespace clod {

/// "base.key", or "key" at the root.
std::string join_path(const std::string& base, const std::string& key);

/// Throws the InputError of the first such problem in `text`. `file` names the text in messages;
/// `prefix` is the key path of the text's root (an override's key); with `lines` false (an
/// override's value) no line is given.
void check_yaml_keys(const std::string& text, const std::string& file, const std::string& prefix,
                     bool lines);

}  // namespace clod
