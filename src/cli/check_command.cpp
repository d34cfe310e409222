// `clod check SCENARIO.yaml [--set KEY=VALUE ...]`: validate and print what the run would be.
#include <fmt/format.h>

#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "contact/pair_table.hpp"
#include "engine/check_report.hpp"
#include "engine/simulation.hpp"
#include "io/scenario_yaml.hpp"

namespace clod::cli {
namespace {

std::string bytes(double b) {
  if (b < 1024.0 * 1024.0) {
    return fmt::format("{:.0f} KiB", b / 1024.0);
  }
  if (b < 1024.0 * 1024.0 * 1024.0) {
    return fmt::format("{:.1f} MiB", b / (1024.0 * 1024.0));
  }
  return fmt::format("{:.2f} GiB", b / (1024.0 * 1024.0 * 1024.0));
}

/// The scenario's size, its time step against the Rayleigh and Hertz times, the neighbour list.
void print_overview(const std::string& file, const Scenario& sc, const Simulation& sim) {
  const TimeStepReport& ts = sim.time_step_report();
  std::printf("scenario        %s (digest %s)\n", file.c_str(), sc.digest.c_str());
  std::printf("bodies          %zu (spheres %zu), templates %zu, materials %zu, geometries %zu\n",
              sim.bodies().size(), sim.spheres().size(), sc.templates.size(), sc.materials.size(),
              sc.geometries.size());
  std::printf("smallest sphere %.4g m\n", ts.smallest_radius);
  std::printf("Rayleigh step   %.4g s\n", ts.rayleigh);
  std::printf("time step       %.4g s = %.3f of Rayleigh (%s)\n", sim.dt(),
              ts.rayleigh > 0 ? sim.dt() / ts.rayleigh : 0.0,
              sc.simulation.time_step > 0 ? "given" : "rayleigh_fraction");
  std::printf("Hertz time      %.4g s at %.3g m/s (%.1f steps per contact)\n", ts.hertz, ts.speed,
              ts.hertz / sim.dt());
  std::printf("duration        %.6g s = %lld steps\n", sc.simulation.duration,
              static_cast<long long>(std::llround(sc.simulation.duration / sim.dt())));
  std::printf("neighbour skin  %.4g m, %zu candidate pair%s, %zu wall pair%s at the start\n",
              sim.neighbors().skin(), sim.pairs().size(), sim.pairs().size() == 1 ? "" : "s",
              sim.wall_pairs().size(), sim.wall_pairs().size() == 1 ? "" : "s");
}

/// Each template's mass properties (at scale 1) and its principal frame.
void print_templates(const Scenario& sc, const Simulation& sim) {
  for (std::size_t t = 0; t < sc.templates.size(); ++t) {
    const TemplateSpec& spec = sc.templates[t];
    const TemplateMass& m = sim.template_masses()[t];
    const double rho = sc.materials[static_cast<std::size_t>(spec.material)].density;
    std::printf(
        "template %-10s %zu sphere(s), volume %.6g m^3, mass %.6g kg (scale 1), integration "
        "error estimate %.2g\n",
        spec.name.c_str(), spec.spheres.size(), m.volume, rho * m.volume, m.relative_error);
    std::printf(
        "  principal frame: centre of mass shifted by [%.6g, %.6g, %.6g] m, rotated by "
        "quaternion [%.6g, %.6g, %.6g, %.6g] (w, x, y, z; principal -> template)\n",
        m.shift.x, m.shift.y, m.shift.z, m.rotation.w, m.rotation.x, m.rotation.y, m.rotation.z);
    std::printf("  principal inertia [%.6g, %.6g, %.6g] kg m^2, bounding radius %.6g m\n",
                rho * m.principal.x, rho * m.principal.y, rho * m.principal.z, m.bounding_radius);
  }
}

/// The factories' plans and the interaction table's effective moduli.
void print_factories_and_pairs(const Scenario& sc, const Simulation& sim) {
  for (const FactoryReport& f : sim.factory_reports()) {
    std::printf("factory %-10s %lld particles planned, %.6g kg; %lld placed at t = 0\n",
                f.name.c_str(), static_cast<long long>(f.planned), f.planned_mass,
                static_cast<long long>(f.placed));
  }
  for (const InteractionSpec& i : sc.interactions) {
    const PairLaw& law = sim.laws()(i.material_a, i.material_b);
    std::printf("pair %-10s %-10s E* %.4g Pa, G* %.4g Pa, e %.3g, mu %.3g, mu_r %.3g\n",
                sc.materials[static_cast<std::size_t>(i.material_a)].name.c_str(),
                sc.materials[static_cast<std::size_t>(i.material_b)].name.c_str(), law.hertz.e_star,
                law.hertz.g_star, i.restitution, i.friction, i.rolling_friction);
  }
}

/// The JKR pairs' pull-off force, cut-off and Bond number at the extreme sphere sizes.
void print_cohesion(const Scenario& sc, const CheckReport& rep) {
  for (const CohesionScale& c : rep.cohesion) {
    const InteractionSpec& i = sc.interactions[static_cast<std::size_t>(c.interaction)];
    std::printf("cohesion %s-%s  JKR gamma %.4g J/m^2 (%s)\n",
                sc.materials[static_cast<std::size_t>(i.material_a)].name.c_str(),
                sc.materials[static_cast<std::size_t>(i.material_b)].name.c_str(), i.surface_energy,
                c.wall ? "sphere on wall, R* = r" : "two equal spheres, R* = r/2");
    for (const auto& [what, s] :
         {std::pair{"smallest", c.smallest}, std::pair{"largest", c.largest}}) {
      std::printf(
          "  %-8s sphere r %.4g m: pull-off 3 pi gamma R* %.4g N, cut-off delta_c %.4g m, "
          "Bond number %s\n",
          what, s.radius, s.pull_off, s.cutoff,
          s.bond > 0.0 ? fmt::format("{:.3g}", s.bond).c_str() : "- (no gravity)");
    }
  }
}

/// The bonded pairs' stiffnesses, strengths and critical step.
void print_bonds(const Simulation& sim, const CheckReport& rep) {
  const TimeStepReport& ts = sim.time_step_report();
  for (const CheckBond& b : rep.bonds) {
    const char* names = b.names.c_str();
    if (b.radius == 0.0) {
      std::printf("bond %-21s no template of these materials\n", names);
      continue;
    }
    const BondReport& r = b.report;
    std::printf(
        "bond %-21s R_B %.4g m, k_n %.4g N/m, k_t %.4g N/m, k_b %.4g N m, k_twist %.4g N m\n",
        names, r.section.radius, r.k_n, r.k_t, r.k_b, r.k_twist);
    std::printf(
        "     %-21s breaks at F_n %.4g N (tension), F_t %.4g N, M_b %.4g N m, M_twist %.4g N m\n",
        "", r.tensile_force, r.shear_force, r.bending_moment, r.twisting_moment);
    std::printf(
        "     %-21s bonded-pair step %.4g s (r = %.4g m) vs Rayleigh %.4g s; forms at %.4g s\n", "",
        r.critical_step, b.radius, ts.rayleigh, b.form_at);
    if (b.step_too_large) {
      print_warning(fmt::format("time step {:.4g} s is above the bonded-pair step {:.4g} s of {}",
                                sim.dt(), r.critical_step, b.names));
    }
  }
}

}  // namespace

void add_check_command(CLI::App& app, CommandContext& ctx) {
  struct Args {
    std::string scenario;
    std::vector<std::string> overrides;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("check", "Validate a scenario and print its numbers");
  cmd->add_option("scenario", args->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--set", args->overrides, "Override a scenario key")->take_all();
  cmd->callback([args, &ctx] {
    const ScenarioLoad load = load_scenario(args->scenario, args->overrides);
    const Scenario& sc = load.scenario;
    const Simulation sim(sc);
    print_overview(args->scenario, sc, sim);
    print_templates(sc, sim);
    print_factories_and_pairs(sc, sim);
    const CheckReport rep = check_report(sim);
    print_cohesion(sc, rep);
    print_bonds(sim, rep);
    std::printf("memory          about %s for the stores\n", bytes(rep.memory_bytes).c_str());
    for (const auto& w : load.warnings) {
      print_warning(w);
    }
    for (const auto& w : sim.warnings()) {
      print_warning(w);
    }
    std::printf("ok\n");
    ctx.exit_code = 0;
  });
}

}  // namespace clod::cli
