// One step's stages (MODELS.md section 6) and the thread team they run on. A fork and a join of
// an OpenMP team, or a barrier, is a point where one thread waits for the other, and on a step of
// half a millisecond each costs: with libgomp's short spin (cli/openmp_wait.cpp) a futex sleep
// and wake, tens of microseconds (ARCHITECTURE.md, "Threads that wait"). So the step has two
// parallel regions: the kick, drift and displacement check (kick_drift), and the contact forces
// with the body stage as their tail (contacts_and_bodies); between them the serial neighbour
// stage, whose rebuilds have teams of their own. Every thread takes the same share of the bodies
// (share_begin) in both, so the work needs no barrier beyond the force stage's own.
#include <omp.h>

#include <atomic>

#include "core/parallel.hpp"
#include "engine/simulation.hpp"
#include "engine/stage_timer.hpp"

namespace clod {

void Simulation::hold_prescribed(Hold when) {
  hold_prescribed(when, 0, static_cast<std::int64_t>(bodies_.size()));
}

void Simulation::hold_prescribed(Hold when, std::int64_t k0, std::int64_t k1) {
  for (const std::int32_t index : prescribed_) {
    SpecialBody& sb = special_[static_cast<std::size_t>(index)];
    if (sb.local < k0 || sb.local >= k1) {
      continue;  // another thread's body
    }
    const auto k = static_cast<std::size_t>(sb.local);
    if (when == Hold::before_drift) {
      sb.saved_position = bodies_.position[k];
      sb.saved_orientation = bodies_.orientation[k];
      continue;
    }
    if (when == Hold::after_drift) {
      // The prescribed motion, exactly: x + V dt and the rotation by W dt.
      bodies_.position[k] = sb.saved_position + sb.velocity * dt_;
      bodies_.orientation[k] =
          normalized(from_rotation_vector(sb.angular_velocity * dt_) * sb.saved_orientation);
    }
    bodies_.velocity[k] = sb.velocity;
    bodies_.angular_velocity[k] = sb.angular_velocity;
    hold_angular_momentum(k);
    if (when == Hold::after_drift && single_spheres_) {
      pack_single_sphere(k);  // (clumps: update_sphere_range repacks every sphere after)
    }
  }
}

void Simulation::add_external_loads() {
  add_external_loads(0, static_cast<std::int64_t>(bodies_.size()), bodies_.force.data(),
                     bodies_.torque.data());
}

void Simulation::add_external_loads(std::int64_t k0, std::int64_t k1, Vec3* f, Vec3* t) {
  for (const SpecialBody& sb : special_) {  // in list order on any split: the same sums
    if (sb.local >= k0 && sb.local < k1) {
      f[sb.local] += sb.force;
      t[sb.local] += sb.torque;
    }
  }
}

void Simulation::integrate_stage() {
  if (factories_pending_) {
    run_factories(true);
  }
  // The walls where they are at the end of the step, like the spheres (before the drift: the
  // displacement check in it adds their travel).
  if (!meshes_.empty()) {
    move_meshes(static_cast<double>(step_ + 1) * dt_);
  }
  drift_due_ = kick_drift();
}

void Simulation::neighbor_stage() {
  // A wall that appears or goes (its activity window) changes the candidates: rebuild.
  const bool switched = update_activity(time_ + dt_);
  const NeighborList::Due due = drift_due_;  // checked by the drift's team
  if (switched || due == NeighborList::Due::all) {
    rebuild_neighbors();
  } else if (due == NeighborList::Due::meshes) {
    // Only the moving meshes have outrun the skin: their candidates alone, no reorder.
    neighbors_.rebuild_meshes(spheres_, walls_, meshes_, ranges_);
    build_mesh_time_ = mesh_time_;
  }
}

void Simulation::contact_stage() {
  form_due_bonds(time_ + dt_);
  if (bonds_.size() == 0 && (!single_spheres_ || spheres_.force.size() == bodies_.force.size())) {
    contacts_and_bodies();
    return;
  }
  compute_contacts(dt_, dt_);  // times its own stages: contacts, bonds
  StageTimer t(stage_seconds_, Stage::bodies);
  body_stage();
}

void Simulation::contacts_and_bodies() {
  summary_valid_ = false;  // the contacts change
  ForceStage stage = context_.force;
  stage.history_dt = dt_;
  stage.single_spheres = single_spheres_;
  // One-sphere bodies' loads are the spheres' (reduce_to_bodies swaps the arrays): the tail
  // works on the spheres' arrays, swapped after the region.
  struct Tail {
    Simulation* sim;
    Vec3* f;
    Vec3* t;
    std::atomic<bool> bad{false};
    double split = 0.0;  ///< thread 0's clock when the loads were in
  } tail{this, single_spheres_ ? spheres_.force.data() : bodies_.force.data(),
         single_spheres_ ? spheres_.torque.data() : bodies_.torque.data()};
  stage.tail.context = &tail;
  stage.tail.run = [](void* context, std::int64_t th, std::int64_t team) {
    Tail& a = *static_cast<Tail*>(context);
    Simulation& s = *a.sim;
    if (th == 0) {
      a.split = omp_get_wtime();
    }
    const auto n = static_cast<std::int64_t>(s.bodies_.size());
    const std::int64_t k0 = share_begin(n, th, team), k1 = share_begin(n, th + 1, team);
    if (!s.single_spheres_) {
      reduce_body_range(s.spheres_, s.bodies_, k0, k1);
    }
    if (s.body_range(k0, k1, a.f, a.t)) {
      a.bad.store(true, std::memory_order_relaxed);
    }
  };
  const double start = omp_get_wtime();
  evaluate_contacts(stage);
  if (single_spheres_) {
    reduce_to_bodies(spheres_, bodies_, true, light_min_);  // the swap
  }
  motion_suspect_ = tail.bad.load(std::memory_order_relaxed);
  advance_clock();
  stage_seconds_[static_cast<int>(Stage::contacts)] += tail.split - start;
  stage_seconds_[static_cast<int>(Stage::bodies)] += omp_get_wtime() - tail.split;
}

void Simulation::body_stage() {
  reduce_to_bodies(spheres_, bodies_, single_spheres_, light_min_);
  const auto n = static_cast<std::int64_t>(bodies_.size());
  bool bad = false;
#pragma omp parallel if (n >= light_min_) reduction(|| : bad)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto th = static_cast<std::int64_t>(omp_get_thread_num());
    bad = body_range(share_begin(n, th, team), share_begin(n, th + 1, team), bodies_.force.data(),
                     bodies_.torque.data()) ||
          bad;
  }
  motion_suspect_ = bad;
  advance_clock();
}

void Simulation::advance_clock() {
  time_ = static_cast<double>(step_ + 1) * dt_;
  ++step_;
}

void Simulation::load_stage() { accumulate_loads(); }

void Simulation::step() {
  // The stages in order, each timed under its name (the contact stage times its contacts, its
  // bonds and the body stage apart: Stage::count here).
  struct Entry {
    Stage timed;
    void (Simulation::*run)();
  };
  static constexpr Entry kStages[] = {{Stage::integrate, &Simulation::integrate_stage},
                                      {Stage::neighbor, &Simulation::neighbor_stage},
                                      {Stage::count, &Simulation::contact_stage},
                                      {Stage::loads, &Simulation::load_stage}};
  for (const Entry& e : kStages) {
    if (e.timed == Stage::count) {
      (this->*e.run)();
    } else {
      StageTimer t(stage_seconds_, e.timed);
      (this->*e.run)();
    }
  }
}

}  // namespace clod
