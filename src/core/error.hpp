#pragma once
// Input errors are values at the edges: they carry the file, line and key they are about.
#include <stdexcept>
#include <string>

namespace clod {

/// Where in an input file something is; line 0 means "not known" (e.g. a command-line override).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

/// A problem in the user's input. Printed as one line; `clod` exits with code 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string message_;
};

/// A run that stopped because its state stopped meaning anything (a blow-up): `clod` prints the
/// one line and exits with code 3.
class RunAborted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run stopped by SIGINT or SIGTERM inside a command that cannot go on without it (an
/// experiment's stage): its checkpoint is written, `clod` prints the line and exits with
/// 128 + the signal, as a shell reports a process killed by it.
class RunInterrupted : public std::runtime_error {
 public:
  RunInterrupted(const std::string& what, int signal) : std::runtime_error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

/// "file:line: key: message" (line omitted when unknown, key omitted when empty).
std::string format_input_error(const SourceLocation& where, const std::string& key,
                               const std::string& message);

}  // namespace clod
