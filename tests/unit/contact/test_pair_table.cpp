#include "contact/pair_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace clod {
namespace {

MaterialSpec material(const char* name, double youngs, double poisson) {
  MaterialSpec m;
  m.name = name;
  m.density = 2000.0;
  m.poisson = poisson;
  m.youngs_modulus = youngs;
  m.shear_modulus = youngs / (2.0 * (1.0 + poisson));
  return m;
}

TEST(EffectiveModuli, MatchModelsSectionZero) {
  const MaterialSpec a = material("soil", 2.7e8, 0.35), b = material("steel", 2.1e11, 0.29);
  const double e_star = 1.0 / ((1 - 0.35 * 0.35) / 2.7e8 + (1 - 0.29 * 0.29) / 2.1e11);
  EXPECT_NEAR(effective_youngs(a, b), e_star, 1e-12 * e_star);
  // 1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j
  const double g_star =
      1.0 / (2 * (2 - 0.35) * (1 + 0.35) / 2.7e8 + 2 * (2 - 0.29) * (1 + 0.29) / 2.1e11);
  EXPECT_NEAR(effective_shear(a, b), g_star, 1e-12 * g_star);
  EXPECT_EQ(effective_youngs(a, b), effective_youngs(b, a));
  EXPECT_EQ(effective_shear(a, b), effective_shear(b, a));
  // Like materials: E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu)).
  EXPECT_NEAR(effective_youngs(a, a), 2.7e8 / (2 * (1 - 0.35 * 0.35)), 1e-6);
  EXPECT_NEAR(effective_shear(a, a), a.shear_modulus / (2 * (2 - 0.35)), 1e-6);
}

Scenario three_materials() {
  Scenario sc;
  sc.materials = {material("soil", 2.7e8, 0.35), material("steel", 2.1e11, 0.29),
                  material("straw", 1e9, 0.3)};
  InteractionSpec soil_steel;
  soil_steel.material_a = 1;  // given as [steel, soil]
  soil_steel.material_b = 0;
  soil_steel.restitution = 0.4;
  soil_steel.friction = 0.5;
  soil_steel.rolling_friction = 0.05;
  soil_steel.rolling_limiter = RollingLimiter::contact;
  InteractionSpec soil_soil;
  soil_soil.restitution = 0.336;
  soil_soil.friction = 0.212;
  soil_soil.rolling_friction = 0.0;  // no rolling resistance, whatever the model says
  soil_soil.rolling_model = RollingModel::standard;
  soil_soil.clamp_tension = true;
  sc.interactions = {soil_steel, soil_soil};
  return sc;
}

TEST(PairTable, BindsEveryGivenPairSymmetrically) {
  const Scenario sc = three_materials();
  const PairTable t = PairTable::build(sc);
  ASSERT_EQ(t.material_count(), 3);
  const PairLaw& ab = t(0, 1);
  const PairLaw& ba = t(1, 0);
  ASSERT_TRUE(ab.defined);
  ASSERT_TRUE(ba.defined);
  EXPECT_EQ(ab.hertz.e_star, ba.hertz.e_star);
  EXPECT_EQ(ab.hertz.g_star, ba.hertz.g_star);
  EXPECT_EQ(ab.hertz.damping, ba.hertz.damping);
  EXPECT_EQ(ab.hertz.friction, ba.hertz.friction);
  EXPECT_EQ(ab.rolling.model, ba.rolling.model);
  EXPECT_EQ(ab.rolling.limiter, ba.rolling.limiter);

  EXPECT_EQ(ab.hertz.e_star, effective_youngs(sc.materials[0], sc.materials[1]));
  EXPECT_EQ(ab.hertz.g_star, effective_shear(sc.materials[0], sc.materials[1]));
  EXPECT_EQ(ab.hertz.damping, hertz_mindlin_damping(0.4));
  EXPECT_NEAR(ab.hertz.tangential_ratio, std::sqrt(4.0 * ab.hertz.g_star / ab.hertz.e_star), 1e-15);
  EXPECT_EQ(ab.hertz.friction, 0.5);
  EXPECT_FALSE(ab.hertz.clamp_tension);
  EXPECT_EQ(ab.rolling.model, RollingModel::standard);
  EXPECT_EQ(ab.rolling.friction, 0.05);
  EXPECT_TRUE(ab.rolling.limiter);

  const PairLaw& aa = t(0, 0);
  ASSERT_TRUE(aa.defined);
  EXPECT_TRUE(aa.hertz.clamp_tension);
  EXPECT_EQ(aa.hertz.friction, 0.212);
  EXPECT_EQ(aa.rolling.model, RollingModel::none);  // mu_r = 0 switches rolling resistance off
  EXPECT_EQ(t.max_range(), 0.0);
}

TEST(PairTable, PairsNotGivenStayUndefined) {
  const PairTable t = PairTable::build(three_materials());
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      const bool given = (a == 0 && b == 0) || (a + b == 1);
      EXPECT_EQ(t(a, b).defined, given) << a << "," << b;
      EXPECT_EQ(t(a, b).defined, t(b, a).defined);
    }
  }
  EXPECT_EQ(t(2, 2).hertz.e_star, 0.0);
  const PairTable empty = PairTable::build(Scenario{});
  EXPECT_EQ(empty.material_count(), 0);
}

TEST(PairTable, LawsCombineTheirSubModelsDeclarations) {
  // Hertz-Mindlin alone carries the tangential spring (3 doubles) and no extra columns; type A
  // rolling (mu_r > 0) with the contact limiter adds the spin directions and the limiter's columns.
  Scenario sc = three_materials();
  {
    const PairTable t = PairTable::build(sc);
    const SubmodelTraits plain = t(0, 0).traits;
    EXPECT_EQ(plain.history, unsigned{kHistoryTangential});
    EXPECT_EQ(plain.history_width, 3);
    EXPECT_EQ(plain.columns, 0u);
    EXPECT_FALSE(t(0, 0).extended);
    EXPECT_EQ(t(0, 1).traits.columns, unsigned{kColumnsLimiter | kColumnsRollingA});
    EXPECT_FALSE(t(0, 1).extended);
  }
  // JKR with type C: the rolling spring too (6 doubles), the extended arithmetic, the JKR and
  // type C columns; EEPA: the largest overlap (4 doubles) and its columns.
  sc.interactions[0].cohesion = CohesionModel::jkr;
  sc.interactions[0].surface_energy = 0.1;
  sc.interactions[0].rolling_model = RollingModel::epsd;
  sc.interactions[0].rolling_limiter = RollingLimiter::none;
  sc.interactions[1].normal_model = NormalModel::eepa;
  const PairTable t = PairTable::build(sc);
  const PairLaw& c = t(1, 0);
  EXPECT_EQ(c.traits.history, unsigned{kHistoryTangential | kHistoryRolling});
  EXPECT_EQ(c.traits.history_width, 6);
  EXPECT_EQ(c.traits.columns, unsigned{kColumnsExtended | kColumnsJkr | kColumnsRollingC});
  EXPECT_TRUE(c.extended);
  const PairLaw& e = t(0, 0);
  EXPECT_EQ(e.traits.history, unsigned{kHistoryTangential | kHistoryMaxOverlap});
  EXPECT_EQ(e.traits.history_width, 4);
  EXPECT_EQ(e.traits.columns, unsigned{kColumnsExtended | kColumnsEepa});
  EXPECT_TRUE(e.extended);
}

}  // namespace
}  // namespace clod
