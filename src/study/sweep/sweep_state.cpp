#include "study/sweep/sweep_state.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "study/experiment/experiment.hpp"

namespace clod::study {

const char* to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::pending:
      return "pending";
    case CaseStatus::running:
      return "running";
    case CaseStatus::finished:
      return "finished";
    case CaseStatus::failed:
      return "failed";
    case CaseStatus::interrupted:
      return "interrupted";
    case CaseStatus::changed:
      return "changed";
  }
  return "pending";
}

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

std::vector<Figure> read_headline(const Json& experiment);

}  // namespace

fs::path case_dir(const std::string& dir, const SweepCase& c) {
  fs::path named = fs::path(dir) / "cases" / c.name;
  // A sweep folder from before the plain disk lost its "_1000x" is read where it is.
  fs::path legacy = fs::path(dir) / "cases" / legacy_case_name(c.options);
  std::error_code ec;
  if (legacy != named && !fs::exists(named, ec) && fs::is_directory(legacy, ec)) {
    return legacy;
  }
  return named;
}
fs::path lock_path(const std::string& dir, const SweepCase& c) {
  return case_dir(dir, c).string() + ".lock";
}

void rename_legacy_cases(const std::string& dir, const SweepPlan& plan) {
  for (const SweepCase& c : plan.cases) {
    const fs::path named = fs::path(dir) / "cases" / c.name;
    const fs::path found = case_dir(dir, c);
    if (found != named) {
      fs::rename(found, named);
    }
  }
}

std::optional<Json> read_json(const fs::path& p) {
  std::ifstream f(p);
  if (!f) {
    return std::nullopt;
  }
  try {
    return Json::parse(f);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a torn file reads as absent: the case runs again
  }
}

void write_json_file(const fs::path& p, const Json& j) { write_file_atomic(p, j.dump(2) + "\n"); }

CaseState read_state(const std::string& dir, const SweepCase& c) {
  CaseState s;
  const std::optional<Json> j = read_json(case_dir(dir, c) / "case.json");
  if (!j) {
    return s;
  }
  s.attempt = j->value("attempt", 0);
  const std::string status = j->value("status", "");
  if (j->value("digest", "") != c.digest) {
    s.status = CaseStatus::changed;
    return s;
  }
  if (status == "finished") {
    const std::optional<Json> e = read_json(case_dir(dir, c) / "experiment.json");
    if (e) {
      s.status = CaseStatus::finished;
      s.headline = read_headline(*e);
      s.wall_seconds = j->value("wall_seconds", 0.0);
      s.warnings = e->value("warnings", std::vector<std::string>{});
      return s;
    }
    s.status = CaseStatus::interrupted;
  } else if (status == "running") {
    s.status = lock_busy(lock_path(dir, c)) ? CaseStatus::running : CaseStatus::interrupted;
  } else if (status == "failed") {
    s.status = CaseStatus::failed;
    s.reason = j->value("reason", "");
    s.exit_code = j->value("exit_code", 0);
  }
  return s;
}

std::vector<CaseState> read_states(const std::string& dir, const SweepPlan& plan) {
  std::vector<CaseState> out;
  for (const SweepCase& c : plan.cases) {
    out.push_back(read_state(dir, c));
  }
  return out;
}

namespace {

std::vector<Figure> read_headline(const Json& experiment) {
  std::vector<Figure> out;
  if (experiment.contains("headline")) {
    for (const auto& [key, v] : experiment["headline"].items()) {
      // An undefined figure (NaN, written as null: an angle of a heap that did not form) reads
      // back as NaN, not as an error.
      const bool number = v.contains("value") && v["value"].is_number();
      out.push_back({key, number ? v["value"].get<double>() : std::nan(""), v.value("unit", ""),
                     v.value("what", "")});
    }
  }
  return out;
}

}  // namespace

}  // namespace clod::study
