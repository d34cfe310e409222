#include "io/vtk.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace clod {
namespace {

/// Collects data arrays for the appended section and writes the XML that points into it.
class VtuWriter {
 public:
  void add_float64(const std::string& name, int components, const std::vector<double>& data) {
    arrays_.push_back({name, "Float64", components, to_bytes(data)});
  }
  void add_int64(const std::string& name, int components, const std::vector<std::int64_t>& data) {
    arrays_.push_back({name, "Int64", components, to_bytes(data)});
  }
  void add_uint8(const std::string& name, const std::vector<std::uint8_t>& data) {
    arrays_.push_back({name, "UInt8", 1, to_bytes(data)});
  }

  /// Arrays named "Points", "connectivity", "offsets", "types" are placed in their sections;
  /// the others are point data (`point_count` long) or cell data.
  void write(const std::string& path, std::size_t points, std::size_t cells,
             const std::vector<std::string>& point_data, const std::vector<std::string>& cell_data,
             const std::string& field_xml) const {
    std::ofstream out(path, std::ios::binary);
    if (!out) {
      throw std::runtime_error(fmt::format("cannot write {}", path));
    }
    std::uint64_t offset = 0;
    std::vector<std::uint64_t> offsets;
    for (const auto& a : arrays_) {
      offsets.push_back(offset);
      offset += sizeof(std::uint64_t) + a.bytes.size();
    }
    auto tag = [&](std::size_t k) {
      const Array& a = arrays_[k];
      return fmt::format(
          "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
          "offset=\"{}\"/>\n",
          a.type, a.name, a.components, offsets[k]);
    };
    auto find = [&](const std::string& name) {
      for (std::size_t k = 0; k < arrays_.size(); ++k) {
        if (arrays_[k].name == name) {
          return k;
        }
      }
      throw std::logic_error("vtu array missing: " + name);
    };
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n<UnstructuredGrid>\n"
        << field_xml
        << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", points, cells);
    out << "<PointData>\n";
    for (const auto& n : point_data) {
      out << tag(find(n));
    }
    out << "</PointData>\n<CellData>\n";
    for (const auto& n : cell_data) {
      out << tag(find(n));
    }
    out << "</CellData>\n<Points>\n"
        << tag(find("Points")) << "</Points>\n<Cells>\n"
        << tag(find("connectivity")) << tag(find("offsets")) << tag(find("types"))
        << "</Cells>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
    for (const auto& a : arrays_) {
      const std::uint64_t n = a.bytes.size();
      out.write(reinterpret_cast<const char*>(&n), sizeof n);
      out.write(a.bytes.data(), static_cast<std::streamsize>(a.bytes.size()));
    }
    out << "\n</AppendedData>\n</VTKFile>\n";
    if (!out) {
      throw std::runtime_error(fmt::format("error writing {}", path));
    }
  }

 private:
  struct Array {
    std::string name, type;
    int components;
    std::vector<char> bytes;
  };
  template <typename T>
  static std::vector<char> to_bytes(const std::vector<T>& v) {
    std::vector<char> b(v.size() * sizeof(T));
    if (!v.empty()) {
      std::memcpy(b.data(), v.data(), b.size());
    }
    return b;
  }
  std::vector<Array> arrays_;
};

/// The `TimeValue` field data that ParaView reads as the frame's time.
std::string time_field(double time) {
  return fmt::format(
      "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
      "format=\"ascii\">{:.17g}</DataArray></FieldData>\n",
      time);
}

/// Cells of n points drawn as one VTK_VERTEX each.
void add_vertex_cells(VtuWriter& w, std::size_t n) {
  std::vector<std::int64_t> conn(n), offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    conn[k] = static_cast<std::int64_t>(k);
    offsets[k] = static_cast<std::int64_t>(k + 1);
  }
  w.add_int64("connectivity", 1, conn);
  w.add_int64("offsets", 1, offsets);
  w.add_uint8("types", std::vector<std::uint8_t>(n, 1));
}

void push(std::vector<double>& out, const Vec3& v) {
  out.push_back(v.x);
  out.push_back(v.y);
  out.push_back(v.z);
}

}  // namespace

void VtkSeries::add(double time, const std::string& file) {
  frames_.emplace_back(time, file);
  const std::string path = dir_ + "/" + name_ + ".pvd";
  std::ofstream out(path);
  if (!out) {
    throw std::runtime_error(fmt::format("cannot write {}", path));
  }
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, f] : frames_) {
    out << fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, f);
  }
  out << "</Collection>\n</VTKFile>\n";
}

void write_particles_vtu(const std::string& path, const Simulation& sim) {
  const SphereStore& s = sim.spheres();
  const BodyStore& b = sim.bodies();
  const std::size_t n = s.size();
  std::vector<double> points, radius, velocity, omega;
  std::vector<std::int64_t> id, component;
  points.reserve(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto body = static_cast<std::size_t>(s.body[k]);
    push(points, s.position[k]);
    radius.push_back(s.radius[k]);
    // From the body, at the end of the step (the packed copy the contact forces read is that of
    // the step's first half kick, half a step behind).
    push(velocity, b.velocity[body] + cross(b.angular_velocity[body], s.offset[k]));
    push(omega, b.angular_velocity[body]);
    id.push_back(b.id[body]);
    component.push_back(static_cast<std::int64_t>(k) - b.sphere_begin[body]);
  }
  VtuWriter w;
  w.add_float64("Points", 3, points);
  w.add_float64("radius", 1, radius);
  w.add_float64("velocity", 3, velocity);
  w.add_float64("angular_velocity", 3, omega);
  w.add_int64("id", 1, id);
  w.add_int64("component", 1, component);
  add_vertex_cells(w, n);
  const std::string field = time_field(sim.time());
  w.write(path, n, n, {"radius", "velocity", "angular_velocity", "id", "component"}, {}, field);
}

void write_bodies_vtu(const std::string& path, const Simulation& sim) {
  const BodyStore& b = sim.bodies();
  const std::size_t n = b.size();
  std::vector<double> points, scale, mass, velocity, omega, quat, a1, a2, a3;
  std::vector<std::int64_t> id, tmpl;
  for (std::size_t k = 0; k < n; ++k) {
    push(points, b.position[k]);
    scale.push_back(b.scale[k]);
    mass.push_back(b.mass[k]);
    push(velocity, b.velocity[k]);
    push(omega, b.angular_velocity[k]);
    const Quat& q = b.orientation[k];
    for (double c : {q.w, q.x, q.y, q.z}) {
      quat.push_back(c);
    }
    push(a1, rotate(q, Vec3{1, 0, 0}));
    push(a2, rotate(q, Vec3{0, 1, 0}));
    push(a3, rotate(q, Vec3{0, 0, 1}));
    id.push_back(b.id[k]);
    tmpl.push_back(b.template_index[k]);
  }
  VtuWriter w;
  w.add_float64("Points", 3, points);
  w.add_int64("id", 1, id);
  w.add_int64("template", 1, tmpl);
  w.add_float64("scale", 1, scale);
  w.add_float64("mass", 1, mass);
  w.add_float64("velocity", 3, velocity);
  w.add_float64("angular_velocity", 3, omega);
  w.add_float64("orientation", 4, quat);
  w.add_float64("axis_1", 3, a1);
  w.add_float64("axis_2", 3, a2);
  w.add_float64("axis_3", 3, a3);
  add_vertex_cells(w, n);
  const std::string field = time_field(sim.time());
  w.write(path, n, n,
          {"id", "template", "scale", "mass", "velocity", "angular_velocity", "orientation",
           "axis_1", "axis_2", "axis_3"},
          {}, field);
}

void write_bonds_vtu(const std::string& path, const Simulation& sim) {
  const SphereStore& s = sim.spheres();
  const BondStore& bonds = sim.bonds();
  const std::size_t n = s.size(), nb = bonds.size();
  std::vector<double> points, stress;
  std::vector<std::int64_t> conn, offsets, end;
  std::vector<std::uint8_t> types(nb, 3), intact;  // VTK_LINE
  points.reserve(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    push(points, s.position[k]);
  }
  for (std::size_t b = 0; b < nb; ++b) {
    conn.push_back(bonds.i[b]);
    conn.push_back(bonds.j[b]);
    offsets.push_back(static_cast<std::int64_t>(2 * (b + 1)));
    intact.push_back(bonds.end[b] == 0 ? 1 : 0);
    end.push_back(bonds.end[b]);
    stress.push_back(bonds.end[b] == 0 ? bonds.sigma[b] : 0.0);
  }
  VtuWriter w;
  w.add_float64("Points", 3, points);
  w.add_uint8("intact", intact);
  w.add_int64("end", 1, end);
  w.add_float64("normal_stress", 1, stress);
  w.add_int64("connectivity", 1, conn);
  w.add_int64("offsets", 1, offsets);
  w.add_uint8("types", types);
  const std::string field = time_field(sim.time());
  w.write(path, n, nb, {}, {"intact", "end", "normal_stress"}, field);
}

namespace {

/// A mesh geometry: its triangles where they are now, with the normal pressure the particles put
/// on each (sum of the normal contact forces on the triangle over its area, Pa) as cell data.
/// A geometry frame's field data: the time (ParaView's TimeValue) and the geometry's load.
std::string geometry_field_data(const Simulation& sim, int geometry) {
  const GeometryLoad& load = sim.loads()[static_cast<std::size_t>(geometry)];
  return fmt::format(
      "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
      "format=\"ascii\">{:.17g}</DataArray><DataArray type=\"Float64\" Name=\"force\" "
      "NumberOfComponents=\"3\" NumberOfTuples=\"1\" format=\"ascii\">{:.9g} {:.9g} {:.9g}"
      "</DataArray></FieldData>\n",
      sim.time(), load.force.x, load.force.y, load.force.z);
}

/// A removed geometry (outside its activity window) is written with no cells, so that ParaView
/// shows it gone while its series keeps one frame per step.
void write_mesh_vtu(const std::string& path, const Simulation& sim, int geometry,
                    const std::string& field) {
  const MeshWall& mesh = sim.meshes()[static_cast<std::size_t>(sim.mesh_of(geometry))];
  const std::size_t nt = mesh.active ? mesh.triangles.size() : 0;
  std::vector<double> force_n(nt, 0.0);
  const WallPairs& w = sim.wall_pairs();
  for (std::size_t q = static_cast<std::size_t>(w.mesh_row0); q < w.size(); ++q) {
    if (!w.active[q] || w.geometry[q] != geometry || w.triangle[q] < 0) {
      continue;
    }
    force_n[static_cast<std::size_t>(w.triangle[q])] += std::fabs(dot(w.force[q], w.normal[q]));
  }
  std::vector<double> points, pressure(nt);
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types(nt, 5);  // VTK_TRIANGLE
  if (mesh.active) {
    for (const Vec3& p : mesh.vertices) {
      push(points, p);
    }
  }
  for (std::size_t t = 0; t < nt; ++t) {
    for (std::int32_t v : mesh.triangles[t]) {
      conn.push_back(v);
    }
    offsets.push_back(static_cast<std::int64_t>(conn.size()));
    const double area = 0.5 * norm(cross(mesh.vertex(static_cast<std::int32_t>(t), 1) -
                                             mesh.vertex(static_cast<std::int32_t>(t), 0),
                                         mesh.vertex(static_cast<std::int32_t>(t), 2) -
                                             mesh.vertex(static_cast<std::int32_t>(t), 0)));
    pressure[t] = area > 0.0 ? force_n[t] / area : 0.0;
  }
  const std::size_t npts = points.size() / 3;
  VtuWriter wr;
  wr.add_float64("Points", 3, points);
  wr.add_float64("pressure", 1, pressure);
  wr.add_int64("connectivity", 1, conn);
  wr.add_int64("offsets", 1, offsets);
  wr.add_uint8("types", types);
  wr.write(path, npts, nt, {}, {"pressure"}, field);
}

}  // namespace

void write_geometry_vtu(const std::string& path, const Simulation& sim, int geometry) {
  if (sim.mesh_of(geometry) >= 0) {
    write_mesh_vtu(path, sim, geometry, geometry_field_data(sim, geometry));
    return;
  }
  std::vector<double> points;
  std::vector<std::int64_t> conn, offsets;
  std::vector<std::uint8_t> types;
  auto quad = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const auto base = static_cast<std::int64_t>(points.size() / 3);
    for (const Vec3* p : {&a, &b, &c, &d}) {
      push(points, *p);
    }
    for (std::int64_t k = 0; k < 4; ++k) {
      conn.push_back(base + k);
    }
    offsets.push_back(static_cast<std::int64_t>(conn.size()));
    types.push_back(9);  // VTK_QUAD
  };
  // A plane is drawn as a square around its point, as large as the particle cloud.
  double extent = 0.0;
  for (const Vec3& x : sim.spheres().position) {
    extent = std::fmax(extent, norm(x));
  }
  for (const Primitive& p : sim.primitives()) {
    if (p.geometry != geometry || !p.active) {
      continue;  // removed: no cells
    }
    if (p.kind == PrimitiveKind::rectangle || p.kind == PrimitiveKind::plane) {
      Vec3 u = p.u, v = p.v;
      double hu = p.half_u, hv = p.half_v;
      if (p.kind == PrimitiveKind::plane) {
        const Vec3 helper = std::fabs(p.normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        u = normalized(cross(p.normal, helper));
        v = cross(p.normal, u);
        hu = hv = std::fmax(1.0, 2.0 * extent);
      }
      quad(p.origin - hu * u - hv * v, p.origin + hu * u - hv * v, p.origin + hu * u + hv * v,
           p.origin - hu * u + hv * v);
    } else {
      const Vec3 a = p.normal;
      const Vec3 helper = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
      const Vec3 e1 = normalized(cross(a, helper)), e2 = cross(a, e1);
      const double h = p.half_length > 0.0 ? p.half_length : std::fmax(1.0, 2.0 * extent);
      const int segments = 48;
      for (int k = 0; k < segments; ++k) {
        const double t0 = 2.0 * M_PI * k / segments, t1 = 2.0 * M_PI * (k + 1) / segments;
        const Vec3 r0 = p.radius * (std::cos(t0) * e1 + std::sin(t0) * e2);
        const Vec3 r1 = p.radius * (std::cos(t1) * e1 + std::sin(t1) * e2);
        quad(p.origin + r0 - h * a, p.origin + r1 - h * a, p.origin + r1 + h * a,
             p.origin + r0 + h * a);
      }
    }
  }
  const std::size_t cells = types.size(), npts = points.size() / 3;
  VtuWriter w;
  w.add_float64("Points", 3, points);
  w.add_int64("connectivity", 1, conn);
  w.add_int64("offsets", 1, offsets);
  w.add_uint8("types", types);
  w.write(path, npts, cells, {}, {}, geometry_field_data(sim, geometry));
}

}  // namespace clod
