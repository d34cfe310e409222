// Profile CSV: "x,y" rows with the unit in the header (x_um, "x [mm]") or in a unit column, an
// optional mark column (1 where a segment boundary is), '#' comments. See docs/opener.md.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "opener/profile.hpp"

namespace clod::opener {
namespace {

std::string trim(std::string_view s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) {
    ++a;
  }
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) {
    --b;
  }
  return std::string(s.substr(a, b - a));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  const bool delimited = line.find_first_of(",;\t") != std::string::npos;
  std::string cur;
  for (char c : line) {
    const bool sep = delimited ? (c == ',' || c == ';' || c == '\t')
                               : std::isspace(static_cast<unsigned char>(c)) != 0;
    if (sep) {
      if (delimited || !cur.empty()) {
        out.push_back(trim(cur));
      }
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (delimited || !cur.empty()) {
    out.push_back(trim(cur));
  }
  return out;
}

std::optional<double> to_number(const std::string& s) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') {
    v.remove_prefix(1);
  }
  double value = 0.0;
  const auto res = std::from_chars(v.data(), v.data() + v.size(), value);
  if (v.empty() || res.ec != std::errc() || res.ptr != v.data() + v.size()) {
    return std::nullopt;
  }
  return value;
}

/// Micrometres per unit, or nullopt for an unknown unit.
std::optional<double> um_per_unit(std::string u) {
  u = lower(trim(u));
  if (u == "nm") {
    return 1e-3;
  }
  if (u == "um" || u == "\xc2\xb5m" || u == "\xce\xbcm" || u == "micron" || u == "microns" ||
      u == "micrometre" || u == "micrometer" || u == "micrometres" || u == "micrometers") {
    return 1.0;
  }
  if (u == "mm") {
    return 1e3;
  }
  if (u == "cm") {
    return 1e4;
  }
  if (u == "m") {
    return 1e6;
  }
  return std::nullopt;
}

enum class Column { x, y, unit, mark };

struct ColumnSpec {
  Column role = Column::x;
  std::optional<double> scale;  ///< um per unit, when the header names a unit
};

/// "x", "x_um", "x [um]", "x (mm)", "x/mm", "unit", "mark".
ColumnSpec parse_column(const std::string& raw, const std::string& source, int line) {
  std::string name = lower(trim(raw)), unit;
  for (const char* open : {"[", "("}) {
    const auto p = name.find(open);
    if (p != std::string::npos) {
      const char close = *open == '[' ? ']' : ')';
      const auto q = name.find(close, p);
      unit = name.substr(p + 1, q == std::string::npos ? std::string::npos : q - p - 1);
      name = trim(name.substr(0, p));
    }
  }
  if (unit.empty()) {
    const auto p = name.find_first_of("_/");
    if (p != std::string::npos) {
      unit = name.substr(p + 1);
      name = name.substr(0, p);
    }
  }
  ColumnSpec spec;
  if (name == "x") {
    spec.role = Column::x;
  } else if (name == "y") {
    spec.role = Column::y;
  } else if (name == "unit" || name == "units") {
    spec.role = Column::unit;
  } else if (name == "mark" || name == "marks") {
    spec.role = Column::mark;
  } else {
    throw InputError(SourceLocation{source, line, 0}, raw,
                     "unknown column (expected x, y, unit, mark, e.g. 'x_um,y_um')");
  }
  if (!unit.empty()) {
    spec.scale = um_per_unit(unit);
    if (!spec.scale) {
      throw InputError(SourceLocation{source, line, 0}, raw,
                       fmt::format("unknown unit '{}' (nm, um, mm, cm, m)", unit));
    }
  }
  return spec;
}

}  // namespace

Profile parse_profile_csv(const std::string& text, const std::string& source) {
  Profile prof;
  std::vector<ColumnSpec> columns;
  bool header_seen = false;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const auto hash = raw.find('#');
    const std::string content = trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (content.empty()) {
      continue;
    }
    const std::vector<std::string> fields = split_fields(content);
    if (!header_seen && prof.points.empty() && !to_number(fields.front())) {
      header_seen = true;
      for (const std::string& f : fields) {
        columns.push_back(parse_column(f, source, line));
      }
      auto count = [&](Column c) {
        return std::count_if(columns.begin(), columns.end(),
                             [c](const ColumnSpec& s) { return s.role == c; });
      };
      if (count(Column::x) != 1 || count(Column::y) != 1 || count(Column::unit) > 1 ||
          count(Column::mark) > 1) {
        throw InputError(SourceLocation{source, line, 0}, "",
                         "the header needs one x and one y column (and at most one unit and one "
                         "mark column)");
      }
      const bool header_unit = std::any_of(columns.begin(), columns.end(),
                                           [](const ColumnSpec& s) { return s.scale.has_value(); });
      if (header_unit && count(Column::unit) > 0) {
        throw InputError(SourceLocation{source, line, 0}, "unit",
                         "the unit is given twice: in the header and in a unit column");
      }
      continue;
    }
    if (columns.empty()) {  // no header: x, y and optionally a unit
      columns = {{Column::x, {}}, {Column::y, {}}};
      if (fields.size() >= 3) {
        columns.push_back({Column::unit, {}});
      }
    }
    if (fields.size() != columns.size()) {
      throw InputError(SourceLocation{source, line, 0}, "",
                       fmt::format("expected {} fields, found {}", columns.size(), fields.size()));
    }
    double x = 0.0, y = 0.0, sx = 1.0, sy = 1.0, row_scale = 1.0;
    bool mark = false, has_row_unit = false;
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const ColumnSpec& spec = columns[c];
      const std::string& f = fields[c];
      if (spec.role == Column::unit) {
        const auto s = um_per_unit(f);
        if (!s) {
          throw InputError(SourceLocation{source, line, 0}, "unit",
                           fmt::format("unknown unit '{}' (nm, um, mm, cm, m)", f));
        }
        row_scale = *s;
        has_row_unit = true;
        continue;
      }
      if (spec.role == Column::mark) {
        const auto v = f.empty() ? std::optional<double>(0.0) : to_number(f);
        if (!v || (*v != 0.0 && *v != 1.0)) {
          throw InputError(SourceLocation{source, line, 0}, "mark", "must be 0, 1 or empty");
        }
        mark = *v == 1.0;
        continue;
      }
      const auto v = to_number(f);
      const char* key = spec.role == Column::x ? "x" : "y";
      if (!v) {
        throw InputError(SourceLocation{source, line, 0}, key,
                         fmt::format("'{}' is not a number", f));
      }
      if (!std::isfinite(*v)) {
        throw InputError(SourceLocation{source, line, 0}, key, "non-finite value");
      }
      (spec.role == Column::x ? x : y) = *v;
      (spec.role == Column::x ? sx : sy) = spec.scale.value_or(1.0);
    }
    if (has_row_unit) {
      sx = sy = row_scale;
    }
    prof.points.push_back({x * sx, y * sy});
    prof.source_lines.push_back(line);
    if (mark) {
      prof.marks.push_back(x * sx);
    }
  }
  std::sort(prof.marks.begin(), prof.marks.end());
  validate_profile(prof, source);
  return prof;
}

Profile read_profile_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path, 0, 0}, "", "cannot open the profile CSV");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Profile prof = parse_profile_csv(buffer.str(), path);
  prof.name = std::filesystem::path(path).stem().string();
  prof.description = "imported from " + path;
  return prof;
}

std::string profile_csv(const Profile& profile) {
  // Marks that fall between two points get a point of their own so that they survive the trip.
  std::vector<ProfilePoint> pts = profile.points;
  if (is_x_monotone(profile)) {
    for (double m : profile.marks) {
      const auto it = std::lower_bound(pts.begin(), pts.end(), m,
                                       [](const ProfilePoint& p, double x) { return p.x < x; });
      if (it == pts.begin() || it == pts.end() || it->x == m) {
        continue;
      }
      const ProfilePoint &p = *(it - 1), &q = *it;
      pts.insert(it, {m, p.y + (m - p.x) / (q.x - p.x) * (q.y - p.y)});
    }
  }
  std::string out =
      fmt::format("# clod profile {}: {}\nx_um,y_um,mark\n", profile.name, profile.description);
  for (const ProfilePoint& p : pts) {
    const bool mark =
        std::any_of(profile.marks.begin(), profile.marks.end(), [&](double m) { return m == p.x; });
    out += fmt::format("{:.10g},{:.10g},{}\n", p.x, p.y, mark ? 1 : 0);
  }
  return out;
}

}  // namespace clod::opener
