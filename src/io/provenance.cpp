#include "io/provenance.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <thread>

#include "clod/version.hpp"

namespace clod {

namespace {

template <class Json>
void version_of(Json& j) {
  j["clod_version"] = kVersion;
  j["git_revision"] = kGitRevision;
}

}  // namespace

void add_version(nlohmann::json& j) { version_of(j); }
void add_version(nlohmann::ordered_json& j) { version_of(j); }

void add_provenance(nlohmann::json& j, const std::string& command_line) {
  version_of(j);
  j["command_line"] = command_line;
}

void add_provenance(nlohmann::ordered_json& j, const std::string& command_line) {
  version_of(j);
  j["command_line"] = command_line;
}

std::string version_label() { return fmt::format("clod {} ({})", kVersion, kGitRevision); }

std::string host_name() {
  char buf[256] = {0};
  ::gethostname(buf, sizeof buf - 1);
  return buf;
}

std::string machine_description() {
  return fmt::format("{}, {} cores", host_name(), std::thread::hardware_concurrency());
}

}  // namespace clod
