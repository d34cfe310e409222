// The force stage's two pair-row fillers give the same bits: a bed of one material takes the
// uniform fill (the law known, no lookup per row), a bed of several the general one.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "engine/simulation.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

/// A pile of 64 spheres in contact, moving and spinning, on a floor, with `law` for every pair;
/// with `second_sphere_material`, sphere 0 is of a second material, identical to the first.
Scenario pile_of_64(const InteractionSpec& law, bool second_sphere_material) {
  Scenario sc = test::one_material(0.5, 0.3, 0.0, 1.0e7);
  sc.interactions[0] = law;
  sc.materials.push_back(test::make_material("spare", 2500.0, 1.0e7, 0.3));
  for (const int b : {0, 1}) {
    InteractionSpec row = law;
    row.material_a = b;
    row.material_b = 1;
    sc.interactions.push_back(row);
  }
  const double r = 0.01;
  const int ball = test::add_ball(sc, r);
  const int spare = test::add_ball(sc, r, "spare_ball");
  sc.templates[static_cast<std::size_t>(spare)].material = 1;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 64; ++k) {
    const Vec3 x{0.0199 * (k % 4), 0.0199 * ((k / 4) % 4), r + 0.0199 * (k / 16)};
    test::add_particle(sc, k == 0 && second_sphere_material ? spare : ball, x,
                       Vec3{u(rng), u(rng), u(rng)} * 0.05, Vec3{u(rng), u(rng), u(rng)} * 20.0);
  }
  test::add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  return sc;
}

TEST(Simulation, OneMaterialsRowsGiveTheBitsOfTheGeneralRows) {
  // With every sphere of one material the force stage fills its pair rows knowing the law (no
  // lookup per row, only the law's extra inputs); with one sphere of a second, identical
  // material, by the general fill, which looks each row's law up. The trajectories must be the
  // same to the bit, for a plain law and for laws with extra inputs: EEPA (the largest overlap)
  // with the contact rolling limiter (its caps), and JKR (R*^{1/3}) with type C rolling (the
  // rolling spring and inverse inertias).
  InteractionSpec plain;
  plain.restitution = 0.5;
  plain.friction = 0.3;
  InteractionSpec eepa = plain;
  eepa.normal_model = NormalModel::eepa;
  eepa.eepa.plasticity_ratio = 0.6;
  eepa.eepa.pull_off_force = 1e-4;
  eepa.rolling_friction = 0.2;
  eepa.rolling_limiter = RollingLimiter::contact;
  InteractionSpec jkr = plain;
  jkr.cohesion = CohesionModel::jkr;
  jkr.surface_energy = 0.5;
  jkr.rolling_friction = 0.2;
  jkr.rolling_model = RollingModel::epsd;
  for (const auto& [name, law] :
       {std::pair{"plain", plain}, std::pair{"eepa", eepa}, std::pair{"jkr", jkr}}) {
    Simulation uniform(pile_of_64(law, false));
    Simulation general(pile_of_64(law, true));
    ASSERT_EQ(uniform.dt(), general.dt()) << name;
    uniform.run_steps(500);
    general.run_steps(500);
    EXPECT_GT(uniform.contact_count(), 64) << name;
    ASSERT_EQ(uniform.contact_count(), general.contact_count()) << name;
    const BodyStore& a = uniform.bodies();
    const BodyStore& b = general.bodies();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
      ASSERT_EQ(a.position[k], b.position[k]) << name << ", body " << k;
      ASSERT_EQ(a.velocity[k], b.velocity[k]) << name << ", body " << k;
      ASSERT_EQ(a.angular_velocity[k], b.angular_velocity[k]) << name << ", body " << k;
    }
  }
}

}  // namespace
}  // namespace clod
