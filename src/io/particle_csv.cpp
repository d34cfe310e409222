#include "io/particle_csv.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

namespace clod {
namespace {

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    const auto a = cell.find_first_not_of(" \t\r");
    const auto b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

void read_particle_csv(const std::string& path, int template_index, const SourceLocation& where,
                       const std::string& key, std::vector<ParticleSpec>& out,
                       const std::string* only_template) {
  std::ifstream in(path);
  if (!in) throw InputError(where, key, fmt::format("cannot open the particle file '{}'", path));
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    header = split_csv(line);
    break;
  }
  const std::array<const char*, 15> names{"id", "x",  "y",     "z",  "vx", "vy", "vz", "wx",
                                          "wy", "wz", "scale", "qw", "qx", "qy", "qz"};
  std::array<int, 15> column{};
  column.fill(-1);
  int template_column = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (header[c] == names[k]) column[k] = static_cast<int>(c);
    }
    if (header[c] == "template") template_column = static_cast<int>(c);
  }
  if (only_template && template_column < 0) {
    throw InputError(SourceLocation{path, line_no > 0 ? line_no : 1, 0}, "template",
                     "the header has no such column (needed by only_template)");
  }
  const bool has_q = column[11] >= 0 && column[12] >= 0 && column[13] >= 0 && column[14] >= 0;
  for (std::size_t k = 0; k < 4; ++k) {
    if (column[k] < 0) {
      throw InputError(SourceLocation{path, line_no > 0 ? line_no : 1, 0}, names[k],
                       "the header has no such column (need id,x,y,z; vx..wz optional)");
    }
  }
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const auto cells = split_csv(line);
    if (only_template) {
      const auto c = static_cast<std::size_t>(template_column);
      if (c >= cells.size() || cells[c] != *only_template) continue;
    }
    std::array<double, 15> v{};
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (column[k] < 0) continue;
      const auto c = static_cast<std::size_t>(column[k]);
      if (c >= cells.size()) {
        throw InputError(SourceLocation{path, line_no, 0}, names[k],
                         "the row is missing this column");
      }
      std::size_t used = 0;
      double value = 0.0;
      try {
        value = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[c].size() || !std::isfinite(value)) {
        throw InputError(SourceLocation{path, line_no, 0}, names[k],
                         fmt::format("expected a number, got '{}'", cells[c]));
      }
      v[k] = value;
    }
    ParticleSpec p;
    p.template_index = template_index;
    p.id = static_cast<std::int64_t>(v[0]);
    if (static_cast<double>(p.id) != v[0] || p.id < 0) {
      throw InputError(SourceLocation{path, line_no, 0}, "id", "expected a whole number >= 0");
    }
    p.position = {v[1], v[2], v[3]};
    p.velocity = {v[4], v[5], v[6]};
    p.angular_velocity = {v[7], v[8], v[9]};
    if (column[10] >= 0) {
      p.scale = v[10];
      if (!(p.scale > 0.0)) {
        throw InputError(SourceLocation{path, line_no, 0}, "scale", "must be > 0");
      }
    }
    if (has_q) {
      const double len = std::sqrt(v[11] * v[11] + v[12] * v[12] + v[13] * v[13] + v[14] * v[14]);
      if (!(len > 0.0)) throw InputError(SourceLocation{path, line_no, 0}, "qw", "zero quaternion");
      p.orientation = {v[11] / len, v[12] / len, v[13] / len, v[14] / len};
    }
    p.where = SourceLocation{path, line_no, 0};
    out.push_back(p);
  }
}

}  // namespace clod
