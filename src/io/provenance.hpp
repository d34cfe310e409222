#pragma once
// The provenance fields of every JSON file a command writes about how it was made (run.json,
// experiment.json, sweep.json, summary.json, calibration.json, case.json): the version, the git
// revision, the command line, the host. Written here once, so that the files agree on the keys and
// their order (DESIGN.md: extended, never renamed).
#include <nlohmann/json.hpp>
#include <string>

namespace clod {

/// clod_version and git_revision, appended in that order.
void add_version(nlohmann::json& j);
void add_version(nlohmann::ordered_json& j);
/// clod_version, git_revision and command_line, appended in that order.
void add_provenance(nlohmann::json& j, const std::string& command_line);
void add_provenance(nlohmann::ordered_json& j, const std::string& command_line);
/// "clod VERSION (REVISION)": the version in a line of text (the report's header).
std::string version_label();
/// This machine's host name (gethostname), empty when it has none.
std::string host_name();
/// "HOST, N cores": the machine a sweep ran on.
std::string machine_description();

}  // namespace clod
