#include "geometry/stl.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/error.hpp"

namespace clod {
namespace {

constexpr std::size_t kHeader = 80, kCountEnd = 84, kRecord = 50;

[[noreturn]] void fail(const std::string& source, int line, const std::string& message) {
  throw InputError(SourceLocation{source, line, 0}, "", message);
}

std::uint32_t read_u32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return static_cast<std::uint32_t>(u[0]) | (static_cast<std::uint32_t>(u[1]) << 8) |
         (static_cast<std::uint32_t>(u[2]) << 16) | (static_cast<std::uint32_t>(u[3]) << 24);
}

float read_f32(const char* p) {
  const std::uint32_t bits = read_u32(p);
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) {
    out.push_back(static_cast<char>((v >> (8 * k)) & 0xffu));
  }
}

void put_f32(std::string& out, double v) {
  const auto f = static_cast<float>(v);
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  put_u32(out, bits);
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) {
    ++i;
  }
  if (bytes.size() - i < 5) {
    return false;
  }
  std::string word(bytes.substr(i, 5));
  std::transform(word.begin(), word.end(), word.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  // An ASCII file is text: a NUL byte in the first kilobyte means a binary header that happens
  // to start with "solid" (several exporters write exactly that).
  const std::string_view head = bytes.substr(0, std::min<std::size_t>(bytes.size(), 1024));
  return word == "solid" && head.find('\0') == std::string_view::npos;
}

TriMesh parse_binary(std::string_view bytes, const std::string& source) {
  if (bytes.size() < kCountEnd) {
    fail(source, 0,
         fmt::format("truncated binary STL: {} bytes, the header alone needs {}", bytes.size(),
                     kCountEnd));
  }
  const std::uint32_t n = read_u32(bytes.data() + kHeader);
  const std::size_t need = kCountEnd + kRecord * static_cast<std::size_t>(n);
  if (n == 0) {
    fail(source, 0, "the STL file has no triangles");
  }
  if (bytes.size() < need) {
    fail(source, 0,
         fmt::format("truncated binary STL: the header announces {} triangles ({} bytes), the "
                     "file has {} bytes",
                     n, need, bytes.size()));
  }
  if (bytes.size() > need) {
    fail(source, 0,
         fmt::format("binary STL with {} bytes after the {} announced triangles",
                     bytes.size() - need, n));
  }
  TriMesh mesh;
  mesh.vertices.reserve(3 * static_cast<std::size_t>(n));
  mesh.triangles.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const char* rec = bytes.data() + kCountEnd + kRecord * static_cast<std::size_t>(i);
    const auto base = static_cast<std::int32_t>(mesh.vertices.size());
    for (int v = 0; v < 3; ++v) {
      const char* p = rec + 12 + 12 * v;  // skip the stored normal, it is recomputed when needed
      const Vec3 x{read_f32(p), read_f32(p + 4), read_f32(p + 8)};
      if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) {
        fail(source, 0, fmt::format("triangle {} has a non-finite coordinate", i + 1));
      }
      mesh.vertices.push_back(x);
    }
    mesh.triangles.push_back({base, base + 1, base + 2});
  }
  return mesh;
}

/// A line-oriented reader of ASCII STL that knows its line number for error messages.
class AsciiReader {
 public:
  AsciiReader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  TriMesh parse() {
    TriMesh mesh;
    bool in_solid = false;
    while (next_line()) {
      const std::string_view kw = word(0);
      if (kw.empty()) {
        continue;
      }
      if (kw == "solid") {
        in_solid = true;
      } else if (kw == "endsolid") {
        in_solid = false;
      } else if (kw == "facet") {
        if (!in_solid) {
          fail(source_, line_, "'facet' outside 'solid ... endsolid'");
        }
        read_facet(mesh);
      } else {
        fail(source_, line_, fmt::format("expected 'facet' or 'endsolid', found '{}'", kw));
      }
    }
    if (in_solid) {
      fail(source_, line_, "truncated ASCII STL: 'endsolid' is missing");
    }
    if (mesh.triangles.empty()) {
      fail(source_, line_, "the STL file has no triangles");
    }
    return mesh;
  }

 private:
  void read_facet(TriMesh& mesh) {
    expect_line("outer");
    const auto base = static_cast<std::int32_t>(mesh.vertices.size());
    for (int v = 0; v < 3; ++v) {
      expect_line("vertex");
      Vec3 p;
      double* xyz[3] = {&p.x, &p.y, &p.z};
      for (int k = 0; k < 3; ++k) {
        const std::string_view tok = word(1 + k);
        double value = 0.0;
        const auto res = std::from_chars(tok.data(), tok.data() + tok.size(), value);
        if (tok.empty() || res.ec != std::errc() || res.ptr != tok.data() + tok.size()) {
          fail(source_, line_, fmt::format("'vertex' needs three numbers, found '{}'", tok));
        }
        if (!std::isfinite(value)) {
          fail(source_, line_, "non-finite vertex coordinate");
        }
        *xyz[k] = value;
      }
      mesh.vertices.push_back(p);
    }
    expect_line("endloop");
    expect_line("endfacet");
    mesh.triangles.push_back({base, base + 1, base + 2});
  }

  void expect_line(std::string_view keyword) {
    do {
      if (!next_line()) {
        fail(source_, line_, fmt::format("truncated ASCII STL: expected '{}'", keyword));
      }
    } while (word(0).empty());
    if (word(0) != keyword) {
      fail(source_, line_, fmt::format("expected '{}', found '{}'", keyword, word(0)));
    }
  }

  bool next_line() {
    if (pos_ >= bytes_.size()) {
      return false;
    }
    std::size_t end = bytes_.find('\n', pos_);
    if (end == std::string_view::npos) {
      end = bytes_.size();
    }
    current_ = bytes_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_;
    words_.clear();
    std::size_t i = 0;
    while (i < current_.size()) {
      while (i < current_.size() && std::isspace(static_cast<unsigned char>(current_[i]))) {
        ++i;
      }
      std::size_t j = i;
      while (j < current_.size() && !std::isspace(static_cast<unsigned char>(current_[j]))) {
        ++j;
      }
      if (j > i) {
        words_.push_back(current_.substr(i, j - i));
      }
      i = j;
    }
    return true;
  }

  /// The k-th word of the current line, keywords compared in lower case.
  std::string_view word(std::size_t k) {
    if (k >= words_.size()) {
      return {};
    }
    std::string_view w = words_[k];
    if (k == 0) {
      lowered_.assign(w.begin(), w.end());
      std::transform(lowered_.begin(), lowered_.end(), lowered_.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      return lowered_;
    }
    return w;
  }

  std::string_view bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::string_view current_;
  std::vector<std::string_view> words_;
  std::string lowered_;
};

}  // namespace

TriMesh parse_stl(std::string_view bytes, const std::string& source, double weld_tolerance) {
  if (bytes.empty()) {
    fail(source, 0, "empty file, not an STL mesh");
  }
  TriMesh mesh;
  const bool exact_binary =
      bytes.size() >= kCountEnd &&
      bytes.size() ==
          kCountEnd + kRecord * static_cast<std::size_t>(read_u32(bytes.data() + kHeader));
  if (!exact_binary && starts_with_solid(bytes)) {
    mesh = AsciiReader(bytes, source).parse();
  } else {
    mesh = parse_binary(bytes, source);
  }
  weld_vertices(mesh, weld_tolerance);
  if (mesh.triangles.empty()) {
    fail(source, 0, "every triangle of the STL file is degenerate");
  }
  return mesh;
}

TriMesh read_stl(const std::string& path, double weld_tolerance) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail(path, 0, "cannot open the STL file");
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  return parse_stl(bytes, path, weld_tolerance);
}

std::string stl_bytes(const TriMesh& mesh, StlFormat format, const std::string& solid_name) {
  std::string out;
  if (format == StlFormat::binary) {
    // The header must not begin with "solid", or readers that trust the first word would take the
    // file for ASCII.
    std::string header = fmt::format("binary STL written by clod: {}, units m", solid_name);
    header.resize(kHeader, ' ');
    out = header;
    out.reserve(kCountEnd + kRecord * mesh.triangles.size());
    put_u32(out, static_cast<std::uint32_t>(mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const Vec3 n = triangle_normal(mesh, i);
      put_f32(out, n.x), put_f32(out, n.y), put_f32(out, n.z);
      for (std::int32_t v : mesh.triangles[i]) {
        const Vec3& p = mesh.vertices[static_cast<std::size_t>(v)];
        put_f32(out, p.x), put_f32(out, p.y), put_f32(out, p.z);
      }
      out.push_back('\0'), out.push_back('\0');  // attribute byte count
    }
    return out;
  }
  out = fmt::format("solid {}\n", solid_name);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Vec3 n = triangle_normal(mesh, i);
    out += fmt::format("  facet normal {:.9e} {:.9e} {:.9e}\n    outer loop\n", n.x, n.y, n.z);
    for (std::int32_t v : mesh.triangles[i]) {
      const Vec3& p = mesh.vertices[static_cast<std::size_t>(v)];
      out += fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", p.x, p.y, p.z);
    }
    out += "    endloop\n  endfacet\n";
  }
  out += fmt::format("endsolid {}\n", solid_name);
  return out;
}

void write_stl(const TriMesh& mesh, const std::string& path, StlFormat format,
               const std::string& solid_name) {
  const std::string bytes = stl_bytes(mesh, format, solid_name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace clod
