// The LIGGGHTS 3.8 deck of a scenario in the exported subset (liggghts_subset.cpp refuses the
// rest). The mapping, term by term, is docs/crosscheck.md's table; the comments here say why a
// term is written as it is.
#include "export/liggghts_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "clod/version.hpp"
#include "engine/simulation.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"

namespace clod {
namespace {

/// An axis-aligned bounding box grown point by point.
struct Bounds {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -1.0 * lo;
  void add(const Vec3& p, double r = 0.0) {
    lo = {std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
    hi = {std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
  }
  bool empty() const { return !(lo.x <= hi.x); }
};

/// A wall of the deck: a non-virtual geometry as a triangle mesh placed at t = 0. Planes, boxes
/// and rectangles are flat, so their meshes are exact; they are meshes rather than LIGGGHTS'
/// primitive walls because only mesh/surface/stress reports the force and torque on a wall.
struct Wall {
  const GeometrySpec* spec = nullptr;
  TriMesh mesh;
  std::string id;  ///< LIGGGHTS fix id
};

std::string fix_id(const std::string& name) {
  std::string id = "g_";
  for (char c : name) {
    id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return id;
}

/// An infinite plane as a rectangle that covers `extent` projected onto it, plus `pad`.
TriMesh plane_mesh(const PlaneSpec& p, const Bounds& extent, double pad) {
  const Vec3 n = normalized(p.normal);
  const auto [u, v] = plane_axes(n);
  const Vec3 c = 0.5 * (extent.lo + extent.hi);
  const Vec3 centre = c - dot(c - p.point, n) * n;
  double hu = 0.0, hv = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{(k & 1) ? extent.hi.x : extent.lo.x, (k & 2) ? extent.hi.y : extent.lo.y,
                      (k & 4) ? extent.hi.z : extent.lo.z};
    hu = std::max(hu, std::fabs(dot(corner - centre, u)));
    hv = std::max(hv, std::fabs(dot(corner - centre, v)));
  }
  return make_rectangle(centre, {2.0 * (hu + pad), 2.0 * (hv + pad)}, u, v);
}

/// Everything but the planes: the spheres, the walls over the run (a moving mesh sampled at 64
/// times) and the factory regions.
Bounds extent_of(const Simulation& start, const std::vector<Wall>& walls, double duration) {
  Bounds b;
  const SphereStore& s = start.spheres();
  for (std::size_t i = 0; i < s.size(); ++i) {
    b.add(s.position[i], s.radius[i]);
  }
  for (const Wall& w : walls) {
    if (std::holds_alternative<PlaneSpec>(w.spec->shape)) {
      continue;
    }
    const int samples = w.spec->motion.moves() ? 64 : 0;
    for (int k = 0; k <= samples; ++k) {
      const double t = samples > 0 ? duration * k / samples : 0.0;
      for (const Vec3& p : w.mesh.vertices) {
        b.add(w.spec->motion.position(p, t));
      }
    }
  }
  for (const GeometrySpec& g : start.scenario().geometries) {
    if (const auto* box = std::get_if<BoxSpec>(&g.shape)) {
      b.add(box->min);
      b.add(box->max);
    }
  }
  return b;
}

std::vector<Wall> walls_of(const Scenario& sc) {
  std::vector<Wall> walls;
  for (const GeometrySpec& g : sc.geometries) {
    if (g.is_virtual) {
      continue;
    }
    Wall w{&g, {}, fix_id(g.name)};
    if (const auto* box = std::get_if<BoxSpec>(&g.shape)) {
      w.mesh = make_box(box->min, box->max, box->open_top);
    } else if (const auto* r = std::get_if<RectangleSpec>(&g.shape)) {
      Vec3 u, v;
      rectangle_axes(*r, u, v);
      w.mesh = make_rectangle(r->center, {r->size_u, r->size_v}, u, v);
    } else if (const auto* m = std::get_if<MeshSpec>(&g.shape)) {
      w.mesh = m->mesh;
    }
    walls.push_back(std::move(w));
  }
  return walls;
}

std::string vec(const Vec3& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x, v.y, v.z); }

/// The data file: one atom per single-sphere body, ids clod's + 1 (LIGGGHTS ids start at 1), in
/// id order. Clumps are not in it: the deck inserts them (insertion_section), with LIGGGHTS' ids.
/// The density is the body's mass over the sphere's volume, so that LIGGGHTS' mass is clod's to the
/// bit's worth of the formula.
std::string data_file(const Simulation& start, const Bounds& box, int types) {
  const BodyStore& b = start.bodies();
  const SphereStore& s = start.spheres();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!is_clump_template(start.scenario(), b.template_index[i])) {
      order.push_back(i);
    }
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return b.id[i] < b.id[j]; });
  std::string atoms, velocities;
  for (std::size_t i : order) {
    const auto k = static_cast<std::size_t>(b.sphere_begin[i]);
    const double r = s.radius[k];
    const double density = b.mass[i] / (4.0 / 3.0 * M_PI * r * r * r);
    fmt::format_to(std::back_inserter(atoms), "{} {} {:.17g} {:.17g} {}\n", b.id[i] + 1,
                   s.material[k] + 1, 2.0 * r, density, vec(s.position[k]));
    fmt::format_to(std::back_inserter(velocities), "{} {} {}\n", b.id[i] + 1, vec(b.velocity[i]),
                   vec(b.angular_velocity[i]));
  }
  std::string text = fmt::format(
      "LIGGGHTS data file written by clod {} export liggghts\n\n{} atoms\n{} atom types\n\n"
      "{:.17g} {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n",
      kVersion, order.size(), types, box.lo.x, box.hi.x, box.lo.y, box.hi.y, box.lo.z, box.hi.z);
  if (!order.empty()) {
    text += "\nAtoms\n\n" + atoms + "\nVelocities\n\n" + velocities;
  }
  return text;
}

/// The per-material and per-pair properties. Pairs absent from the interaction table cannot meet
/// (clod's validation says so); LIGGGHTS wants every entry, so they get harmless values.
std::string properties(const Scenario& sc) {
  const std::size_t n = sc.materials.size();
  std::string young, poisson;
  for (const MaterialSpec& m : sc.materials) {
    const double e =
        m.youngs_modulus > 0.0 ? m.youngs_modulus : 2.0 * m.shear_modulus * (1.0 + m.poisson);
    young += fmt::format(" {:.17g}", e);
    poisson += fmt::format(" {:.17g}", m.poisson);
  }
  std::vector<double> e(n * n, 0.5), mu(n * n, 0.0);
  for (const InteractionSpec& i : sc.interactions) {
    const auto a = static_cast<std::size_t>(i.material_a),
               b = static_cast<std::size_t>(i.material_b);
    e[a * n + b] = e[b * n + a] = i.restitution;
    mu[a * n + b] = mu[b * n + a] = i.friction;
  }
  std::string es, mus;
  for (std::size_t k = 0; k < n * n; ++k) {
    es += fmt::format(" {:.17g}", e[k]);
    mus += fmt::format(" {:.17g}", mu[k]);
  }
  return fmt::format(
      "fix m1 all property/global youngsModulus peratomtype{}\n"
      "fix m2 all property/global poissonsRatio peratomtype{}\n"
      "fix m3 all property/global coefficientRestitution peratomtypepair {}{}\n"
      "fix m4 all property/global coefficientFriction peratomtypepair {}{}\n",
      young, poisson, n, es, n, mus);
}

/// The walls: one mesh/surface/stress each (torque about clod's torque point), one wall/gran
/// over all of them, and their motions. clod moves a geometry by its translations, then rotates
/// it about a centre that travels with them; LIGGGHTS superposes move/mesh fixes in the order
/// given and carries a later rotation's axis with the earlier moves, so the order is the same.
std::string wall_section(const std::vector<Wall>& walls, const std::string& model) {
  if (walls.empty()) {
    return "";
  }
  std::string text, ids;
  for (const Wall& w : walls) {
    text += fmt::format(
        "fix {} all mesh/surface/stress file meshes/{}.stl type {} reference_point {}\n", w.id,
        w.spec->name, w.spec->material + 1, vec(w.spec->torque_point));
    ids += " " + w.id;
  }
  text += fmt::format("fix walls all wall/gran {} mesh n_meshes {} meshes{}\n", model, walls.size(),
                      ids);
  for (const Wall& w : walls) {
    int k = 0;
    for (const Translation& t : w.spec->motion.translations) {
      text += fmt::format("fix mv_{}_{} all move/mesh mesh {} linear {}\n", w.id, k++, w.id,
                          vec(t.velocity));
    }
    if (const auto& r = w.spec->motion.rotation) {
      // move/mesh rotates right-handed about axis with a positive period: a negative rate flips
      // the axis.
      const Vec3 axis = r->omega > 0.0 ? r->axis : -1.0 * r->axis;
      text += fmt::format(
          "fix mv_{}_{} all move/mesh mesh {} rotate origin {} axis {} period {:.17g}\n", w.id, k,
          w.id, vec(r->center), vec(axis), 2.0 * M_PI / std::fabs(r->omega));
    }
  }
  return text;
}

/// The time series: clod's timeseries.csv columns that LIGGGHTS can give, by the same names. With
/// clumps (the group clumps_ of inserted bodies) the kinetic energy is the single spheres' plus
/// the bodies' (ke/multisphere, erotate/multisphere: the atoms' own would count each body's
/// spheres), and `bodies` is not written: no LIGGGHTS 3.8 output counts the bodies.
std::string output_section(const std::vector<Wall>& walls, long long every, bool clumps) {
  std::string title = clumps ? "time,spheres,kinetic_energy" : "time,bodies,spheres,kinetic_energy";
  std::string row = clumps ? "${t},${n},${ke}" : "${t},${n},${n},${ke}", vars;
  for (const Wall& w : walls) {
    const char* names[] = {"fx", "fy", "fz", "f", "tx", "ty", "tz"};
    const int index[] = {1, 2, 3, 0, 4, 5, 6};
    for (int c = 0; c < 7; ++c) {
      const std::string var = fmt::format("{}_{}", w.id, names[c]);
      if (index[c] == 0) {
        vars += fmt::format("variable {} equal sqrt(f_{}[1]^2+f_{}[2]^2+f_{}[3]^2)\n", var, w.id,
                            w.id, w.id);
      } else {
        vars += fmt::format("variable {} equal f_{}[{}]\n", var, w.id, index[c]);
      }
      title += fmt::format(",{}.{}", w.spec->name, names[c]);
      row += fmt::format(",${{{}}}", var);
    }
  }
  const std::string ke =
      clumps ? "compute ke_tc clumps_ ke\ncompute ke_rc clumps_ erotate/sphere\n"
               "compute ke_tm all ke/multisphere\ncompute ke_rm all erotate/multisphere\n"
               "variable ke equal c_ke_t+c_ke_r-c_ke_tc-c_ke_rc+c_ke_tm+c_ke_rm\n"
             : "variable ke equal c_ke_t+c_ke_r\n";
  return fmt::format(
      "compute ke_t all ke\ncompute ke_r all erotate/sphere\n{}"
      "variable t equal step*dt\nvariable n equal count(all)\n"
      "{}fix series all print {} \"{}\" file timeseries.csv screen no title \"{}\"\n",
      ke, vars, every, row, title);
}

std::string dump_formats(int n) {
  std::string f;
  for (int k = 0; k < n; ++k) {
    f += " %.17g";
  }
  return f;
}

}  // namespace

LiggghtsDeck liggghts_deck(const Scenario& sc, const Simulation& start) {
  check_liggghts_subset(sc);
  LiggghtsDeck deck;
  const double dt = start.dt();
  const long long steps = std::llround(sc.simulation.duration / dt);
  const double every_s =
      sc.output.timeseries_every > 0.0 ? sc.output.timeseries_every : sc.simulation.duration / 100;
  const long long every = std::max(1LL, std::llround(every_s / dt));
  std::vector<Wall> walls = walls_of(sc);
  Bounds extent = extent_of(start, walls, sc.simulation.duration);
  if (extent.empty()) {
    extent.add(Vec3{}, 1.0);
  }
  const Vec3 size = extent.hi - extent.lo;
  const double pad = 0.05 * std::max({size.x, size.y, size.z}) + 4.0 * start.neighbors().skin() +
                     1e-3 * std::max(1.0, norm(extent.hi));
  for (Wall& w : walls) {
    if (const auto* p = std::get_if<PlaneSpec>(&w.spec->shape)) {
      w.mesh = plane_mesh(*p, extent, pad);
    }
  }
  Bounds domain = extent;
  for (const Wall& w : walls) {
    for (const Vec3& p : w.mesh.vertices) {
      domain.add(p);
    }
  }
  domain.lo = domain.lo - Vec3{pad, pad, pad};
  domain.hi = domain.hi + Vec3{pad, pad, pad};
  bool clamp = false, friction = false;
  for (const InteractionSpec& i : sc.interactions) {
    clamp = clamp || i.clamp_tension;
    friction = friction || i.friction > 0.0;
  }
  // clamp_tension is per pair in clod but one switch in LIGGGHTS: all pairs must agree.
  for (const InteractionSpec& i : sc.interactions) {
    if (i.clamp_tension != clamp) {
      throw InputError(i.where, "interactions.clamp_tension",
                       "not exported to LIGGGHTS: clamp_tension must be the same for every pair "
                       "(limitForce is one switch of the model)");
    }
  }
  const std::string model =
      std::string("model hertz tangential history") + (clamp ? " limitForce on" : "");
  const int types = static_cast<int>(sc.materials.size());
  std::string in = fmt::format(
      "# LIGGGHTS 3.8 deck written by clod {} ({}) `export liggghts` from {}\n"
      "# scenario digest {}; the mapping is clod's docs/crosscheck.md.\n"
      "atom_style granular\natom_modify map array\nboundary f f f\nnewton off\n"
      "communicate single vel yes\nunits si\n"
      // Steel (E = 2e11 Pa) is above LIGGGHTS' default bound of 1e9 Pa for SI units.
      "hard_particles yes\nprocessors * * *\n"
      "read_data data.clod\n"
      "neighbor {:.17g} bin\nneigh_modify delay 0\n",
      kVersion, kGitRevision, sc.source_file, sc.digest, start.neighbors().skin());
  in += properties(sc);
  in += fmt::format("pair_style gran {}\npair_coeff * *\ntimestep {:.17g}\n", model, dt);
  const double g = norm(sc.simulation.gravity);
  if (g > 0.0) {
    in += fmt::format("fix gravity all gravity {:.17g} vector {}\n", g,
                      vec(sc.simulation.gravity / g));
  }
  in += wall_section(walls, model);
  const std::string inserts = insertion_section(sc, start);
  in += inserts;
  // With clumps too: fix multisphere integrates its bodies and nve/sphere leaves their atoms alone
  // (a free fall of both kinds is exact, tests/validation/test_xcheck_clumps.py).
  in += "fix integrate all nve/sphere\n";
  in += output_section(walls, every, !inserts.empty());
  in += fmt::format(
      "thermo {}\nthermo_style custom step atoms ke\nthermo_modify lost ignore norm no\n"
      "dump final all custom {} final.liggghts id type radius mass x y z vx vy vz omegax omegay "
      "omegaz\n"
      // Dumps print 6 digits by default: too few to count contacts from the positions.
      "dump_modify final format \"%d %d{}\"\n",
      every, std::max(1LL, steps), dump_formats(11));
  if (sc.output.vtk_every > 0.0) {
    in +=
        fmt::format("dump frames all custom {} post/dump*.liggghts id type radius x y z vx vy vz\n",
                    std::max(1LL, std::llround(sc.output.vtk_every / dt)));
  }
  in += fmt::format("run {}\n", steps);
  deck.files.push_back({"in.clod", in});
  deck.files.push_back({"data.clod", data_file(start, domain, types)});
  for (const Wall& w : walls) {
    deck.files.push_back(
        {"meshes/" + w.spec->name + ".stl", stl_bytes(w.mesh, StlFormat::ascii, w.spec->name)});
  }
  deck.command = "mpirun -np 1 liggghts -in in.clod";
  if (friction) {
    deck.notes.push_back(
        "LIGGGHTS caps the tangential force at mu |F_n| with the damped normal force; clod at "
        "mu |F_ne| with the elastic one (docs/crosscheck.md)");
  }
  if (!inserts.empty()) {
    deck.notes.push_back(
        "LIGGGHTS inserts the clumps of the factories with its own random numbers (insert/pack): "
        "the bed is a statistical match of clod's, not the same packing (docs/crosscheck.md "
        "\"Clumps\")");
  }
  std::string readme = fmt::format(
      "LIGGGHTS 3.8 deck of {} written by clod {} export liggghts.\nRun it here with:\n  {}\n"
      "(as root, OpenMPI also needs --allow-run-as-root). It writes timeseries.csv with clod's "
      "column names and final.liggghts.\nThe mapping is clod's docs/crosscheck.md.\n",
      sc.source_file, kVersion, deck.command);
  for (const std::string& n : deck.notes) {
    readme += "Note: " + n + ".\n";
  }
  deck.files.push_back({"README", readme});
  return deck;
}

void write_deck(const LiggghtsDeck& deck, const std::string& dir) {
  namespace fs = std::filesystem;
  for (const DeckFile& f : deck.files) {
    const fs::path path = fs::path(dir) / f.path;
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary);
    out << f.text;
    if (!out.flush()) {
      throw std::runtime_error(fmt::format("cannot write {}", path.string()));
    }
  }
  if (std::any_of(deck.files.begin(), deck.files.end(),
                  [](const DeckFile& f) { return f.path == "in.clod"; })) {
    fs::create_directories(fs::path(dir) / "post");
  }
}

}  // namespace clod
