#include "core/error.hpp"

#include <fmt/format.h>

namespace clod {

std::string format_input_error(const SourceLocation& where, const std::string& key,
                               const std::string& message) {
  std::string out = where.file.empty() ? std::string("<input>") : where.file;
  if (where.line > 0) {
    out += fmt::format(":{}", where.line);
  }
  out += ": ";
  if (!key.empty()) {
    out += fmt::format("{}: ", key);
  }
  out += message;
  return out;
}

InputError::InputError(SourceLocation where, std::string key, std::string message)
    : std::runtime_error(format_input_error(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace clod
