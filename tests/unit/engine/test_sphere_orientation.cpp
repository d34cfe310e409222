// simulation.sphere_orientation: false leaves one-sphere bodies' orientations where they started
// and changes no other bit (an isotropic sphere's motion does not depend on its orientation), on
// 1 and 2 threads; clumps integrate theirs whatever the key says (their spheres' positions follow
// them).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "engine/simulation.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

/// 1,200 spinning spheres at 0.95 diameters in a box (every sphere in contact), or the same
/// positions as two-sphere clumps.
Scenario spinning_bed(bool clumps) {
  Scenario sc = test::one_material(0.5, 0.3, 0.2);
  const double r = 0.005;
  const int ball = test::add_ball(sc, r);
  if (clumps) {
    TemplateSpec& t = sc.templates[static_cast<std::size_t>(ball)];
    t.spheres = {{Vec3{-0.3 * r, 0, 0}, 0.8 * r}, {Vec3{0.3 * r, 0, 0}, 0.8 * r}};
  }
  test::add_spinning_pack(sc, ball, 15, 8, 10, 30.0, 7);
  sc.simulation.parallel_min = 1;
  return sc;
}

struct Motion {
  std::vector<Vec3> x, v, w;
  std::vector<Quat> q;
  double kinetic_energy = 0.0;
};

Motion run(Scenario sc, bool orientation, int threads, int steps) {
  sc.simulation.sphere_orientation = orientation;
  test::ThreadCount t(threads);
  Simulation sim(sc);
  sim.run_steps(steps);
  const BodyStore& b = sim.bodies();
  return {b.position, b.velocity, b.angular_velocity, b.orientation, sim.kinetic_energy()};
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(SphereOrientation, OffChangesNoOtherBitAndKeepsTheStart) {
  const Scenario sc = spinning_bed(false);
  const Motion on = run(sc, true, 1, 50);
  for (int threads : {1, 2}) {
    const Motion off = run(sc, false, threads, 50);
    EXPECT_TRUE(same_bits(off.x, on.x)) << threads << " thread(s)";
    EXPECT_TRUE(same_bits(off.v, on.v)) << threads << " thread(s)";
    EXPECT_TRUE(same_bits(off.w, on.w)) << threads << " thread(s)";
    EXPECT_EQ(off.kinetic_energy, on.kinetic_energy) << threads << " thread(s)";
    std::size_t turned = 0;
    for (std::size_t k = 0; k < off.q.size(); ++k) {
      EXPECT_EQ(off.q[k].w, 1.0);  // the particles start unrotated
      EXPECT_EQ(off.q[k].x, 0.0);
      EXPECT_EQ(off.q[k].y, 0.0);
      EXPECT_EQ(off.q[k].z, 0.0);
      turned += on.q[k].w < 1.0 - 1e-9 ? 1 : 0;
    }
    // 50 steps at up to 50 rad/s: with the key on, every sphere has turned.
    EXPECT_EQ(turned, on.q.size());
  }
}

TEST(SphereOrientation, ClumpsIntegrateTheirsWhateverTheKey) {
  const Scenario sc = spinning_bed(true);
  const Motion on = run(sc, true, 1, 50);
  const Motion off = run(sc, false, 2, 50);
  EXPECT_TRUE(same_bits(off.q, on.q));
  EXPECT_TRUE(same_bits(off.x, on.x));
  EXPECT_TRUE(same_bits(off.w, on.w));
}

TEST(SphereOrientation, FixedSpheresKeepTheirsToo) {
  // A fixed sphere spun by its prescribed motion turns with the key on and not with it off.
  Scenario sc = test::one_material(0.5, 0.3);
  test::add_particle(sc, test::add_ball(sc, 0.002), {}, {}, {0, 0, 50.0});
  sc.particles[0].fixed = true;
  for (bool orientation : {true, false}) {
    sc.simulation.sphere_orientation = orientation;
    Simulation sim(sc);
    sim.run_steps(20);
    const Quat q = sim.bodies().orientation[0];
    EXPECT_EQ(q.w < 1.0 - 1e-9, orientation) << "q.w " << q.w;
    EXPECT_EQ(sim.bodies().angular_velocity[0].z, 50.0);
  }
}

TEST(SphereOrientation, KineticEnergyDoesNotReadIt) {
  // One spinning sphere at rest otherwise, turned 100 ways: its kinetic energy is that of the
  // sphere unturned, bit for bit (in the body frame, the rounding of R^T w changes the last bits
  // most times).
  Scenario sc = test::one_material(0.5, 0.3);
  test::add_particle(sc, test::add_ball(sc, 0.002), {}, {}, {37.1, -12.9, 25.3});
  const double unturned = Simulation(sc).kinetic_energy();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    sc.particles[0].orientation = normalized(Quat{u(rng), u(rng), u(rng), u(rng)});
    differ += Simulation(sc).kinetic_energy() != unturned ? 1 : 0;
  }
  EXPECT_EQ(differ, 0);
}

}  // namespace
}  // namespace clod
