// The simulation's state as one list of fields (engine/state_archive.hpp): what a checkpoint
// holds. The scenario, the tables built from it and the scratch of the stages are not in it: a
// restored run builds them anew from the same scenario.
#include <fmt/format.h>

#include "engine/simulation.hpp"

namespace clod {

template <typename A>
void Simulation::visit_state(A& a) {
  double dt = dt_;
  a.scalar("sim.dt", dt);
  if (dt != dt_) {
    throw StateMismatch(
        fmt::format("the time step is {:.17g} s, the checkpoint's {:.17g} s", dt_, dt));
  }
  a.scalar("sim.time", time_);
  a.scalar("sim.step", step_);
  a.scalar("sim.single_spheres", single_spheres_);
  a.scalar("sim.mesh_time", mesh_time_);
  a.scalar("sim.build_mesh_time", build_mesh_time_);
  a.scalar("sim.factories_pending", factories_pending_);
  a.scalar("sim.next_id", next_id_);
  clod::visit_state(a, bodies_);
  clod::visit_state(a, spheres_);
  clod::visit_state(a, pairs_);
  clod::visit_state(a, walls_);
  neighbors_.visit_state(a);
  clod::visit_state(a, bonds_);
  a.field("sim.bonds_due", bonds_due_);
  a.field("sim.special", special_);
  a.field("sim.loads", loads_);
  a.field("sim.load_stats", load_stats_);
  a.strings("sim.warnings", warnings_);

  // Which walls act (the activity windows are tested at times that need not round alike).
  std::vector<std::uint8_t> active;
  for (const Primitive& p : primitives_) {
    active.push_back(p.active ? 1 : 0);
  }
  for (const MeshWall& m : meshes_) {
    active.push_back(m.active ? 1 : 0);
  }
  const std::size_t walls = active.size();
  a.field("sim.wall_active", active);
  // Factories: the plans are a function of the scenario; where each one stands is not.
  std::vector<std::int64_t> next, placed, failed;
  std::vector<double> budget, placed_mass;
  for (std::size_t f = 0; f < factory_state_.size(); ++f) {
    next.push_back(factory_state_[f].next);
    budget.push_back(factory_state_[f].budget);
    placed.push_back(factory_reports_[f].placed);
    failed.push_back(factory_reports_[f].failed);
    placed_mass.push_back(factory_reports_[f].placed_mass);
  }
  const std::size_t factories = next.size();
  a.field("factory.next", next);
  a.field("factory.budget", budget);
  a.field("factory.placed", placed);
  a.field("factory.failed", failed);
  a.field("factory.placed_mass", placed_mass);
  if constexpr (A::kReading) {
    if (active.size() != walls || next.size() != factories || budget.size() != factories ||
        placed.size() != factories || failed.size() != factories ||
        placed_mass.size() != factories || loads_.size() != load_stats_.size() ||
        loads_.size() != scenario_.geometries.size()) {
      throw StateMismatch("the checkpoint's walls or factories are not the scenario's");
    }
    std::size_t k = 0;
    for (Primitive& p : primitives_) {
      p.active = active[k++] != 0;
    }
    for (MeshWall& m : meshes_) {
      m.active = active[k++] != 0;
    }
    for (std::size_t f = 0; f < factories; ++f) {
      factory_state_[f].next = next[f];
      factory_state_[f].budget = budget[f];
      factory_reports_[f].placed = placed[f];
      factory_reports_[f].failed = failed[f];
      factory_reports_[f].placed_mass = placed_mass[f];
    }
    pairs_.material = spheres_.common_material();  // derived, as at a build
    // The meshes' vertices are a function of their time.
    for (MeshWall& m : meshes_) {
      m.move_to(mesh_time_);
    }
  }
}

void Simulation::save_state(StateWriter& out) const {
  // The list is written once for both directions; writing does not change the state.
  const_cast<Simulation*>(this)->visit_state(out);  // NOLINT(cppcoreguidelines-pro-type-const-cast)
}

void Simulation::restore_state(StateReader& in) {
  summary_valid_ = false;
  visit_state(in);
}

}  // namespace clod
