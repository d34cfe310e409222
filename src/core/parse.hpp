#pragma once
// Text to number, for every reader of user input (YAML values, CSV cells).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace clod {

/// Parses the whole of `s` as a finite double. Subnormal values (which strtod flags with ERANGE
/// although they are exact: a final.csv can hold an angular velocity of 1e-317) are accepted;
/// overflow, trailing characters and an empty string are not.
inline bool parse_finite(const std::string& s, double& value) {
  if (s.empty()) {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) {
    return false;
  }
  if (errno == ERANGE && std::fabs(v) >= 1.0) {
    return false;  // overflow (HUGE_VAL is not finite)
  }
  value = v;
  return true;
}

}  // namespace clod
