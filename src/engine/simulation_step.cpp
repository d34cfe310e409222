// One step's stages (MODELS.md section 6) and the thread team they run on. A fork and a join of
// an OpenMP team, or a barrier, is a point where one thread waits for the other, and on a step of
// half a millisecond each costs: with libgomp's short spin (cli/openmp_wait.cpp) a futex sleep
// and wake, tens of microseconds (ARCHITECTURE.md, "Threads that wait"). So a step whose
// neighbour lists are not due (nearly all) is one parallel region: kick, drift and displacement
// check, a barrier, the contact forces with their phase barrier, a barrier, the body stage
// (step_in_one_region). A step that rebuilds, or one with bonds, takes two or more. Every thread
// takes the same share of the bodies (share_begin) throughout, so the body work needs no barrier
// beyond those.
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
      if (!single_spheres_ || scenario_.simulation.sphere_orientation) {  // as the free spheres
        bodies_.orientation[k] =
            normalized(from_rotation_vector(sb.angular_velocity * dt_) * sb.saved_orientation);
      }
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

bool Simulation::integrate_stage() {
  const double start = omp_get_wtime();
  if (factories_pending_) {
    run_factories(true);
  }
  // The walls where they are at the end of the step, like the spheres (before the drift: the
  // displacement check in it adds their travel).
  if (!meshes_.empty()) {
    move_meshes(static_cast<double>(step_ + 1) * dt_);
  }
  // A wall that appears or goes (its activity window) changes the candidates: rebuild.
  switched_ = update_activity(time_ + dt_);
  stage_seconds_[static_cast<int>(Stage::integrate)] += omp_get_wtime() - start;
  if (!switched_ && bodies_in_tail() && !bonds_due_by(time_ + dt_) &&
      neighbors_.checkable(spheres_)) {
    return step_in_one_region();
  }
  StageTimer t(stage_seconds_, Stage::integrate);
  drift_due_ = kick_drift();
  return false;
}

bool Simulation::step_in_one_region() {
  const double start = omp_get_wtime();
  const auto n = static_cast<std::int64_t>(bodies_.size());
  const auto spheres = static_cast<std::int64_t>(spheres_.size());
  spheres_.hot.resize(spheres_.size());
  spheres_.spin.resize(spheres_.size());
  const double travel = mesh_travel();
  ForceStage stage = force_stage_now();
  BodyTail tail{this, nullptr, nullptr};
  stage.tail = body_tail(tail);
  prepare_contacts(stage);
  team_bits_.assign(static_cast<std::size_t>(omp_get_max_threads()), 0);
  int* bits = team_bits_.data();
  double max_fn = 0.0, drifted = start;
  // The neighbour stage between the drift and the forces is a barrier here when the lists are
  // not due (nearly every step): every thread ors the same bits, in the same order.
#pragma omp parallel if (spheres >= heavy_min_) reduction(max : max_fn)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto th = static_cast<std::int64_t>(omp_get_thread_num());
    bits[th] =
        kick_drift_range(share_begin(n, th, team), share_begin(n, th + 1, team), true, travel);
#pragma omp barrier
    int due = 0;
    for (std::int64_t k = 0; k < team; ++k) {
      due |= bits[k];
    }
    if (th == 0) {
      drifted = omp_get_wtime();
    }
    if (due == 0) {
      contacts_in_team(stage, th, team, max_fn);
    }
  }
  stage_seconds_[static_cast<int>(Stage::integrate)] += drifted - start;
  int due = 0;
  for (const int b : team_bits_) {
    due |= b;
  }
  if (due != 0) {
    drift_due_ = NeighborList::due_of(due);
    return false;
  }
  summary_valid_ = false;  // the contacts changed
  pairs_.max_normal_force = max_fn;
  finish_body_tail(tail, drifted);
  return true;
}

void Simulation::neighbor_stage() {
  const NeighborList::Due due = drift_due_;  // checked by the drift's team
  if (switched_ || due == NeighborList::Due::all) {
    rebuild_neighbors();
  } else if (due == NeighborList::Due::meshes) {
    // Only the moving meshes have outrun the skin: their candidates alone, no reorder.
    neighbors_.rebuild_meshes(spheres_, walls_, meshes_, ranges_);
    build_mesh_time_ = mesh_time_;
  }
}

bool Simulation::bodies_in_tail() const {
  return bonds_.size() == 0 && (!single_spheres_ || spheres_.force.size() == bodies_.force.size());
}

bool Simulation::bonds_due_by(double t) const {
  for (std::size_t k = 0; k < bonds_due_.size(); ++k) {
    if (bonds_due_[k] && bond_table_.laws()[k].form_at <= t) {
      return true;
    }
  }
  return false;
}

void Simulation::contact_stage() {
  form_due_bonds(time_ + dt_);
  if (bodies_in_tail()) {
    contacts_and_bodies();
    return;
  }
  compute_contacts(dt_, dt_);  // times its own stages: contacts, bonds
  StageTimer t(stage_seconds_, Stage::bodies);
  body_stage();
}

ForceStage Simulation::force_stage_now() const {
  ForceStage stage = context_.force;
  stage.history_dt = dt_;
  stage.single_spheres = single_spheres_;  // a factory's clumps may end it
  return stage;
}

ForceStage::Tail Simulation::body_tail(BodyTail& tail) {
  // One-sphere bodies' loads are the spheres' (reduce_to_bodies swaps the arrays): the tail
  // works on the spheres' arrays, swapped after the region (finish_body_tail).
  tail.f = single_spheres_ ? spheres_.force.data() : bodies_.force.data();
  tail.t = single_spheres_ ? spheres_.torque.data() : bodies_.torque.data();
  ForceStage::Tail out;
  out.context = &tail;
  out.run = [](void* context, std::int64_t th, std::int64_t team) {
    BodyTail& a = *static_cast<BodyTail*>(context);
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
  return out;
}

void Simulation::finish_body_tail(const BodyTail& tail, double contacts_from) {
  if (single_spheres_) {
    reduce_to_bodies(spheres_, bodies_, true, light_min_);  // the swap
  }
  motion_suspect_ = tail.bad.load(std::memory_order_relaxed);
  advance_clock();
  stage_seconds_[static_cast<int>(Stage::contacts)] += tail.split - contacts_from;
  stage_seconds_[static_cast<int>(Stage::bodies)] += omp_get_wtime() - tail.split;
}

void Simulation::contacts_and_bodies() {
  summary_valid_ = false;  // the contacts change
  ForceStage stage = force_stage_now();
  BodyTail tail{this, nullptr, nullptr};
  stage.tail = body_tail(tail);
  const double start = omp_get_wtime();
  evaluate_contacts(stage);
  finish_body_tail(tail, start);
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
  // The stages in order, each timed under its name (integrate_stage and contact_stage time
  // their parts themselves).
  if (!integrate_stage()) {
    {
      StageTimer t(stage_seconds_, Stage::neighbor);
      neighbor_stage();
    }
    contact_stage();
  }
  StageTimer t(stage_seconds_, Stage::loads);
  load_stage();
}

}  // namespace clod
