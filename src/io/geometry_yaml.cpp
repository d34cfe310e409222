#include "io/geometry_yaml.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"

namespace clod {
namespace {

namespace fs = std::filesystem;

Vec3 unit(const YamlValue& parent, const std::string& key, const Vec3& fallback) {
  const Vec3 a = parent.get_vec3(key, fallback);
  if (norm(a) <= 0.0) {
    parent[key].fail("must not be the zero vector");
  }
  return normalized(a);
}

double positive(const YamlValue& parent, const std::string& key, const char* unit_name) {
  auto v = parent[key];
  const double x = v.as_double();
  if (x <= 0.0) {
    v.fail(fmt::format("must be > 0 ({})", unit_name));
  }
  return x;
}

int count_key(const YamlValue& parent, const std::string& key, int fallback, int least) {
  auto v = parent.optional(key);
  if (!v) {
    return fallback;
  }
  const std::int64_t n = v->as_int();
  if (n < least || n > 100000) {
    v->fail(fmt::format("must be a whole number in [{}, 100000]", least));
  }
  return static_cast<int>(n);
}

std::array<double, 2> size2(const YamlValue& v) {
  const auto items = v.items();
  if (items.size() != 2) {
    v.fail("expected two numbers [a, b]");
  }
  const std::array<double, 2> s{items[0].as_double(), items[1].as_double()};
  if (s[0] <= 0.0 || s[1] <= 0.0) {
    v.fail("both sizes must be > 0 (m)");
  }
  return s;
}

std::array<int, 2> divisions2(const YamlValue& parent) {
  auto v = parent.optional("divisions");
  if (!v) {
    return {1, 1};
  }
  const auto items = v->items();
  if (items.size() != 2) {
    v->fail("expected two whole numbers [nu, nv]");
  }
  std::array<int, 2> d{};
  for (int k = 0; k < 2; ++k) {
    const std::int64_t n = items[static_cast<std::size_t>(k)].as_int();
    if (n < 1 || n > 10000) {
      v->fail("each division must be a whole number in [1, 10000]");
    }
    d[static_cast<std::size_t>(k)] = static_cast<int>(n);
  }
  return d;
}

/// Welds, drops degenerate triangles and reports open and non-manifold edges of a mesh read
/// from a file, as a note for the run's warnings. `open`: the mesh is an open surface by design
/// (a trough, a shell): its open edges are what it is, not a defect, and are not reported.
void check_file_mesh(TriMesh& mesh, double weld, const std::string& name, const std::string& file,
                     bool open, std::vector<std::string>& notes, const YamlValue& where) {
  const std::size_t welded = weld_vertices(mesh, weld);
  const BoundingBox box = bounding_box(mesh);
  const double diag = box.empty ? 0.0 : norm(box.max - box.min);
  const std::vector<std::size_t> bad = degenerate_triangles(mesh, 1e-12 * diag * diag);
  for (auto it = bad.rbegin(); it != bad.rend(); ++it) {
    mesh.triangles.erase(mesh.triangles.begin() + static_cast<std::ptrdiff_t>(*it));
  }
  if (mesh.triangles.empty()) {
    where.fail(fmt::format("{}: every triangle is degenerate", file));
  }
  if (!bad.empty()) {
    weld_vertices(mesh, 0.0);  // drops the vertices no triangle uses any more
  }
  const MeshReport r = check_mesh(mesh);
  const std::size_t open_edges = open ? 0 : r.open_edges;
  if (welded > 0 || !bad.empty() || open_edges > 0 || r.nonmanifold_edges > 0) {
    notes.push_back(fmt::format(
        "geometries.{}: mesh {}: {} triangles; {} vertices welded (tolerance {:.3g} m), {} "
        "degenerate triangles removed, {} non-manifold edges",
        name, file, mesh.triangles.size(), welded, weld, bad.size(), r.nonmanifold_edges));
    if (!open) {
      notes.back() += fmt::format(", {} open edges", r.open_edges);
    }
  }
}

Kinematics parse_motion(const YamlValue& list) {
  Kinematics k;
  for (const YamlValue& m : list.items()) {
    m.expect_map({"translate", "rotate", "start", "end"});
    const double start = m.get_double("start", 0.0);
    const double end = m.get_double("end", std::numeric_limits<double>::infinity());
    if (start < 0.0) {
      m["start"].fail("must be >= 0 (s)");
    }
    if (m.has("end") && end <= start) {
      m["end"].fail("must be > start (s)");
    }
    const bool tr = m.has("translate"), rot = m.has("rotate");
    if (tr == rot) {
      m.fail("give exactly one of translate or rotate");
    }
    if (tr) {
      auto t = m["translate"];
      t.expect_map({"velocity", "profile"});
      Translation out;
      out.start = start;
      out.end = end;
      if (t.has("velocity") == t.has("profile")) {
        t.fail("give exactly one of velocity [vx, vy, vz] or profile [[t, vx, vy, vz], ...]");
      }
      if (auto v = t.optional("velocity")) {
        out.velocity = v->as_vec3();
      }
      if (auto p = t.optional("profile")) {
        for (const YamlValue& row : p->items()) {
          const auto x = row.items();
          if (x.size() != 4) {
            row.fail("expected [t, vx, vy, vz]");
          }
          VelocityPoint q{x[0].as_double(), {x[1].as_double(), x[2].as_double(), x[3].as_double()}};
          if (!out.profile.empty() && q.time <= out.profile.back().time) {
            row.fail("profile times must increase");
          }
          out.profile.push_back(q);
        }
        if (out.profile.empty()) {
          p->fail("a profile needs at least one point");
        }
      }
      k.translations.push_back(out);
    } else {
      if (k.rotation) {
        m.fail("one rotation per geometry");
      }
      auto r = m["rotate"];
      r.expect_map({"axis", "center", "rpm", "angular_velocity"});
      Rotation out;
      out.start = start;
      out.end = end;
      out.axis = unit(r, "axis", {0, 0, 1});
      out.center = r.get_vec3("center", Vec3{});
      if (r.has("rpm") == r.has("angular_velocity")) {
        r.fail("give exactly one of rpm or angular_velocity (rad/s)");
      }
      out.omega = r.has("rpm") ? r["rpm"].as_double() * 2.0 * std::numbers::pi / 60.0
                               : r["angular_velocity"].as_double();
      k.rotation = out;
    }
  }
  return k;
}

/// What a shape's parser fills: the analytic shape and the torque point, or the mesh.
struct ShapeTarget {
  GeometrySpec& spec;
  MeshSpec& mesh;
  const Scenario& sc;
  bool as_mesh = false;
};

/// Returns whether the shape became a mesh.
bool parse_plane(const YamlValue& p, ShapeTarget& t) {
  p.expect_map({"point", "normal", "size", "divisions"});
  PlaneSpec s;
  s.point = p.get_vec3("point", Vec3{});
  s.normal = unit(p, "normal", {0, 0, 1});
  t.spec.shape = s;
  t.spec.torque_point = s.point;
  if (t.as_mesh) {
    if (!p.has("size")) {
      p.fail("a plane as a mesh needs a finite size: [a, b] (m)");
    }
    const auto d = divisions2(p);
    Vec3 u, w;
    rectangle_axes(RectangleSpec{s.point, 1.0, 1.0, s.normal}, u, w);
    t.mesh.mesh = make_rectangle(s.point, size2(p["size"]), u, w, d[0], d[1]);
    return true;
  }
  if (p.has("size") || p.has("divisions")) {
    p.fail("size and divisions apply only with as_mesh: true");
  }
  return false;
}

bool parse_box(const YamlValue& b, ShapeTarget& t) {
  b.expect_map({"min", "max", "open_top", "divisions"});
  BoxSpec s;
  s.min = b["min"].as_vec3();
  s.max = b["max"].as_vec3();
  s.open_top = b.get_bool("open_top", false);
  if (!(s.max.x > s.min.x && s.max.y > s.min.y && s.max.z > s.min.z)) {
    b["max"].fail("every component of max must exceed min");
  }
  t.spec.shape = s;
  t.spec.torque_point = 0.5 * (s.min + s.max);
  if (t.as_mesh) {
    t.mesh.mesh = make_box(s.min, s.max, s.open_top, count_key(b, "divisions", 1, 1));
    return true;
  }
  if (b.has("divisions")) {
    b["divisions"].fail("applies only with as_mesh: true");
  }
  return false;
}

bool parse_cylinder(const YamlValue& c, ShapeTarget& t) {
  c.expect_map({"center", "axis", "radius", "length", "segments", "side"});
  CylinderSpec s;
  s.center = c.get_vec3("center", Vec3{});
  s.axis = unit(c, "axis", {0, 0, 1});
  s.radius = positive(c, "radius", "m");
  s.length = c.get_double("length", 0.0);
  if (s.length < 0.0) {
    c["length"].fail("must be >= 0 (0 = infinite)");
  }
  t.spec.shape = s;
  t.spec.torque_point = s.center;
  bool is_mesh = false;
  if (t.as_mesh) {
    if (s.length <= 0.0) {
      c.fail("a cylinder as a mesh needs a finite length > 0 (m)");
    }
    t.mesh.mesh =
        make_cylinder(s.center, s.axis, s.radius, s.length, count_key(c, "segments", 48, 3));
    is_mesh = true;
  } else if (c.has("segments")) {
    c["segments"].fail("applies only with as_mesh: true");
  }
  if (auto side = c.optional("side")) {
    const std::string v = side->as_string();
    if (v != "inside" && v != "outside") {
      side->fail("expected inside or outside, got '" + v + "'");
    }
    if (t.as_mesh) {
      side->fail("applies to the analytic cylinder (a mesh is two-sided)");
    }
    s.outside = v == "outside";
    t.spec.shape = s;
  }
  return is_mesh;
}

bool parse_rectangle(const YamlValue& r, ShapeTarget& t) {
  r.expect_map({"center", "size", "normal", "divisions"});
  RectangleSpec s;
  s.center = r.get_vec3("center", Vec3{});
  auto size = r["size"];
  const auto sides = size.items();
  if (sides.size() != 2) {
    size.fail("expected two side lengths [along u, along v] (m)");
  }
  s.size_u = sides[0].as_double();
  s.size_v = sides[1].as_double();
  if (s.size_u <= 0.0 || s.size_v <= 0.0) {
    size.fail("side lengths must be > 0 (m)");
  }
  s.normal = unit(r, "normal", {0, 0, 1});
  t.spec.shape = s;
  t.spec.torque_point = s.center;
  if (t.as_mesh) {
    const auto d = divisions2(r);
    Vec3 u, w;
    rectangle_axes(s, u, w);
    t.mesh.mesh = make_rectangle(s.center, {s.size_u, s.size_v}, u, w, d[0], d[1]);
    return true;
  }
  if (r.has("divisions")) {
    r["divisions"].fail("applies only with as_mesh: true");
  }
  return false;
}

bool parse_disk(const YamlValue& d, ShapeTarget& t) {
  d.expect_map({"center", "normal", "radius", "segments"});
  const Vec3 center = d.get_vec3("center", Vec3{});
  t.mesh.mesh = make_disk(center, unit(d, "normal", {0, 0, 1}), positive(d, "radius", "m"),
                          count_key(d, "segments", 48, 3));
  t.spec.torque_point = center;
  return true;
}

bool parse_cone(const YamlValue& c, ShapeTarget& t) {
  c.expect_map({"center", "axis", "radii", "length", "segments"});
  const Vec3 center = c.get_vec3("center", Vec3{});
  auto radii = c["radii"];
  const auto r = radii.items();
  if (r.size() != 2) {
    radii.fail("expected two radii [r_start, r_end] (m)");
  }
  const double r0 = r[0].as_double(), r1 = r[1].as_double();
  if (r0 < 0.0 || r1 < 0.0 || (r0 == 0.0 && r1 == 0.0)) {
    radii.fail("radii must be >= 0 and not both 0 (m)");
  }
  t.mesh.mesh = make_cone(center, unit(c, "axis", {0, 0, 1}), r0, r1, positive(c, "length", "m"),
                          count_key(c, "segments", 48, 3));
  t.spec.torque_point = center;
  return true;
}

bool parse_mesh_file(const YamlValue& m, ShapeTarget& t) {
  m.expect_map({"file", "scale", "translate", "rotate", "weld_tolerance", "open"});
  auto file = m["file"];
  MeshSpec& mesh = t.mesh;
  mesh.file = file.as_string();
  const std::string& source = t.sc.source_file;
  const std::string path = fs::path(mesh.file).is_absolute() || source.empty()
                               ? mesh.file
                               : (fs::path(source).parent_path() / mesh.file).string();
  try {
    mesh.mesh = read_stl(path);
  } catch (const InputError& e) {
    file.fail(format_input_error(e.where(), e.key(), e.message()));
  }
  const double scale = m.get_double("scale", 1.0);
  if (scale <= 0.0) {
    m["scale"].fail("must be > 0");
  }
  transform_mesh(mesh.mesh, scale, m.get_vec3("rotate", Vec3{}), m.get_vec3("translate", Vec3{}));
  const BoundingBox box = bounding_box(mesh.mesh);
  double weld = 1e-9 * norm(box.max - box.min);
  if (auto w = m.optional("weld_tolerance")) {
    weld = w->as_double();
    if (weld < 0.0) {
      w->fail("must be >= 0 (m)");
    }
  }
  check_file_mesh(mesh.mesh, weld, t.spec.name, mesh.file, m.get_bool("open", false), t.spec.notes,
                  file);
  t.spec.torque_point = surface_centroid(mesh.mesh);
  return true;
}

/// Every shape a geometry may have, in the order their keys are read: one row each.
struct ShapeRow {
  const char* key;
  bool (*parse)(const YamlValue&, ShapeTarget&);
  bool analytic;  ///< an analytic primitive, which `as_mesh: true` turns into a mesh
};
constexpr ShapeRow kShapes[] = {
    {"plane", parse_plane, true},       {"box", parse_box, true},
    {"cylinder", parse_cylinder, true}, {"rectangle", parse_rectangle, true},
    {"disk", parse_disk, false},        {"cone", parse_cone, false},
    {"mesh", parse_mesh_file, false},
};

}  // namespace

void parse_geometries(const YamlValue& v, Scenario& sc) {
  for (auto& [name, g] : v.entries()) {
    g.expect_map({"plane", "box", "cylinder", "mesh", "rectangle", "disk", "cone", "material",
                  "virtual", "torque_point", "as_mesh", "motion", "active_from", "active_until"});
    GeometrySpec spec;
    spec.name = name;
    spec.where = g.where();
    spec.is_virtual = g.get_bool("virtual", false);
    const bool as_mesh = g.get_bool("as_mesh", false);
    int shapes = 0;
    MeshSpec mesh;
    bool is_mesh = false, analytic = false;
    ShapeTarget target{spec, mesh, sc, as_mesh};
    for (const ShapeRow& row : kShapes) {
      if (auto node = g.optional(row.key)) {
        ++shapes;
        is_mesh = row.parse(*node, target) || is_mesh;
        analytic = analytic || row.analytic;
      }
    }
    if (shapes != 1) {
      g.fail("give exactly one shape: plane, box, cylinder, rectangle, mesh, disk or cone");
    }
    if (as_mesh && !analytic) {
      g["as_mesh"].fail("applies to plane, box, cylinder and rectangle (the others are meshes)");
    }
    if (auto motion = g.optional("motion")) {
      if (!is_mesh) {
        motion->fail("only mesh geometries move; give the shape as a mesh (as_mesh: true)");
      }
      spec.motion = parse_motion(*motion);
      if (spec.motion.rotation) {
        spec.torque_point = spec.motion.rotation->center;
      }
    }
    if (is_mesh) {
      spec.shape = std::move(mesh);
    }
    if (auto m = g.optional("material")) {
      spec.material = material_index(sc, *m);
    } else if (!spec.is_virtual) {
      g.fail("a geometry that particles touch needs a material (or virtual: true)");
    }
    spec.torque_point = g.get_vec3("torque_point", spec.torque_point);
    spec.active_from = g.get_double("active_from", spec.active_from);
    spec.active_until = g.get_double("active_until", spec.active_until);
    sc.geometries.push_back(std::move(spec));
  }
}

}  // namespace clod
