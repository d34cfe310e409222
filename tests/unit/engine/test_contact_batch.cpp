// The batched contact arithmetic: the extended (JKR, type C) instantiations against the plain one
// and against the scalar laws.
#include "engine/contact_batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "contact/eepa.hpp"
#include "contact/jkr.hpp"

namespace clod {
namespace {

PairLaw make_law(double gamma, bool cohesive, RollingModel rolling) {
  PairLaw law;
  law.hertz.e_star = 5.0e6;
  law.hertz.g_star = 2.0e6;
  law.hertz.damping = hertz_mindlin_damping(0.4);
  law.hertz.tangential_ratio = std::sqrt(4.0 * law.hertz.g_star / law.hertz.e_star);
  law.hertz.friction = 0.4;
  law.rolling.model = rolling;
  law.rolling.friction = 0.2;
  law.rolling.damping = 0.3;
  law.cohesive = cohesive;
  law.jkr = jkr_params(law.hertz.e_star, gamma);
  derive_pair_law(law);
  law.defined = true;
  return law;
}

/// Random touching sphere pairs of radius 2-3 mm, overlaps up to 2e-5 m.
void fill(ContactBatch& b, const PairLaw* const* laws, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  b.size = 0;
  b.mixed = b.limiter = b.extended = b.cohesive = b.epsd = b.rolling_a = b.eepa = false;
  for (std::size_t k = 0; k < n; ++k) {
    const PairLaw* law = laws[k];
    b.index[k] = static_cast<std::int32_t>(k);
    b.owner[k] = 0;
    b.law[k] = law;
    b.mixed = b.mixed || law != laws[0];
    b.extended = b.extended || law->extended;
    b.cohesive = b.cohesive || law->cohesive;
    b.epsd = b.epsd || law->rolling.model == RollingModel::epsd;
    b.eepa = b.eepa || law->eepa;
    b.rolling_a = b.rolling_a || law->traits.needs(kColumnsRollingA);
    const double ri = 2.5e-3 + 5e-4 * u(rng), rj = 2.5e-3 + 5e-4 * u(rng);
    double nx = u(rng), ny = u(rng), nz = u(rng);
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    const double dist = ri + rj - 1e-5 * (1.0 + u(rng));
    nx *= dist / len;
    ny *= dist / len;
    nz *= dist / len;
    b.f[ContactBatch::kDx][k] = nx;
    b.f[ContactBatch::kDy][k] = ny;
    b.f[ContactBatch::kDz][k] = nz;
    b.f[ContactBatch::kRi][k] = ri;
    b.f[ContactBatch::kRj][k] = rj;
    b.f[ContactBatch::kInvMi][k] = 1.0 / 1e-4;
    b.f[ContactBatch::kInvMj][k] = 1.0 / 2e-4;
    for (int c = 0; c < 3; ++c) {
      b.f[ContactBatch::kDvx + c][k] = 0.1 * u(rng);
      b.f[ContactBatch::kWix + c][k] = 10.0 * u(rng);
      b.f[ContactBatch::kWjx + c][k] = 10.0 * u(rng);
      b.f[ContactBatch::kSix + c][k] = u(rng);
      b.f[ContactBatch::kSjx + c][k] = u(rng);
      b.f[ContactBatch::kXix + c][k] = 1e-6 * u(rng);
      b.f[ContactBatch::kMkx + c][k] = 1e-7 * u(rng);
    }
    b.f[ContactBatch::kLimitI][k] = b.f[ContactBatch::kLimitJ][k] = INFINITY;
    b.f[ContactBatch::kInvIi][k] = 1e7;
    b.f[ContactBatch::kInvIj][k] = 5e6;
    b.size = k + 1;
  }
  fill_laws(b);  // the force stage's own copy of the per-row law fields
  batch_pair_geometry(b);
  // The force stage brings R*^{1/3} of JKR rows from the neighbour list.
  for (std::size_t k = 0; k < n; ++k) {
    if (b.law[k]->cohesive) b.f[ContactBatch::kCbrtR][k] = std::cbrt(b.f[ContactBatch::kREff][k]);
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ContactBatch, PlainRowsGiveTheSameBitsInAnExtendedBatch) {
  const PairLaw plain = make_law(0.0, false, RollingModel::standard);
  const PairLaw sticky = make_law(0.5, true, RollingModel::epsd);
  const std::size_t n = ContactBatch::kCapacity * 3 / 4;
  std::vector<const PairLaw*> only_plain(n, &plain), mixed(n, &plain);
  for (std::size_t k = 0; k < n; k += 3) mixed[k] = &sticky;  // every third row is cohesive
  auto a = std::make_unique<ContactBatch>(), b = std::make_unique<ContactBatch>();
  fill(*a, only_plain.data(), n, 5);
  fill(*b, mixed.data(), n, 5);
  ASSERT_FALSE(a->extended);
  ASSERT_TRUE(b->extended && b->mixed);
  batch_hertz_mindlin(*a, 1e-5);
  batch_hertz_mindlin(*b, 1e-5);
  for (std::size_t k = 0; k < n; ++k) {
    if (mixed[k] != &plain) continue;
    for (int field :
         {ContactBatch::kFx, ContactBatch::kFy, ContactBatch::kFz, ContactBatch::kTix,
          ContactBatch::kTiy, ContactBatch::kTiz, ContactBatch::kTjx, ContactBatch::kTjy,
          ContactBatch::kTjz, ContactBatch::kXix, ContactBatch::kXiy, ContactBatch::kXiz}) {
      EXPECT_TRUE(same_bits(a->f[field][k], b->f[field][k])) << "row " << k << " field " << field;
    }
    EXPECT_EQ(b->f[ContactBatch::kActive][k], 1.0);
  }
}

TEST(ContactBatch, JkrNormalForceIsTheScalarLaw) {
  const PairLaw sticky = make_law(0.5, true, RollingModel::none);
  const std::size_t n = ContactBatch::kCapacity;
  std::vector<const PairLaw*> laws(n, &sticky);
  auto b = std::make_unique<ContactBatch>();
  fill(*b, laws.data(), n, 9);
  // At rest (no relative motion) the force is the JKR force along n.
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) {
      b->f[ContactBatch::kDvx + c][k] = b->f[ContactBatch::kWix + c][k] =
          b->f[ContactBatch::kWjx + c][k] = b->f[ContactBatch::kXix + c][k] = 0.0;
    }
    // Spread the overlaps over the gap too: from below the cut-off to 2e-5 m.
    const double r = b->f[ContactBatch::kREff][k];
    const double dc = jkr_cutoff_overlap(sticky.jkr, r);
    b->f[ContactBatch::kOverlap][k] =
        1.2 * dc + (2e-5 - 1.2 * dc) * static_cast<double>(k) / (n - 1);
  }
  batch_hertz_mindlin(*b, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const double r = b->f[ContactBatch::kREff][k];
    const double ov = b->f[ContactBatch::kOverlap][k];
    const double fn = b->f[ContactBatch::kFx][k] * b->f[ContactBatch::kNx][k] +
                      b->f[ContactBatch::kFy][k] * b->f[ContactBatch::kNy][k] +
                      b->f[ContactBatch::kFz][k] * b->f[ContactBatch::kNz][k];
    const double expected = jkr_force(sticky.jkr, r, ov);
    const bool inside = ov >= jkr_cutoff_overlap(sticky.jkr, r);
    EXPECT_EQ(b->f[ContactBatch::kActive][k], inside ? 1.0 : 0.0) << "row " << k;
    if (inside) {
      EXPECT_NEAR(fn, expected, 1e-9 * 3.0 * M_PI * 0.5 * r) << "row " << k;
    } else {
      EXPECT_EQ(fn, 0.0);
    }
  }
}

/// EEPA rows at n = 3/2: a batch of the one law takes the vectorised pass, a batch that mixes in
/// Hertz rows the scalar one. Both give the same bits, and at rest the normal force is the scalar
/// law's (eepa_force), on loading, unloading and in the adhesive branch.
TEST(ContactBatch, EepaRowsAreTheScalarLawInAUniformAndAMixedBatch) {
  PairLaw soil = make_law(0.0, false, RollingModel::none);
  EepaSpec spec;
  spec.plasticity_ratio = 0.95;
  spec.surface_energy = 0.74;
  spec.pull_off_force = 1e-4;
  soil.eepa = true;
  soil.eepa_params = eepa_params(spec, soil.hertz.e_star);
  derive_pair_law(soil);
  ASSERT_TRUE(soil.eepa_params.three_halves);
  const PairLaw plain = make_law(0.0, false, RollingModel::none);
  const std::size_t n = ContactBatch::kCapacity;
  std::vector<const PairLaw*> only_soil(n, &soil), mixed(n, &soil);
  for (std::size_t k = 1; k < n; k += 3) mixed[k] = &plain;
  auto a = std::make_unique<ContactBatch>(), b = std::make_unique<ContactBatch>();
  fill(*a, only_soil.data(), n, 11);
  fill(*b, mixed.data(), n, 11);
  ASSERT_TRUE(a->eepa && !a->mixed);
  ASSERT_TRUE(b->eepa && b->mixed);
  for (ContactBatch* batch : {a.get(), b.get()}) {
    for (std::size_t k = 0; k < n; ++k) {
      for (int c = 0; c < 3; ++c) {
        batch->f[ContactBatch::kDvx + c][k] = batch->f[ContactBatch::kWix + c][k] =
            batch->f[ContactBatch::kWjx + c][k] = batch->f[ContactBatch::kXix + c][k] = 0.0;
      }
      // Histories from none (loading) to four times the overlap (unloading, adhesive branch).
      batch->f[ContactBatch::kEepaMax][k] =
          batch->f[ContactBatch::kOverlap][k] * static_cast<double>(k % 5);
    }
  }
  batch_hertz_mindlin(*a, 0.0);
  batch_hertz_mindlin(*b, 0.0);
  int pulling = 0, pushing = 0;  // both branches' signs are among the rows
  for (std::size_t k = 0; k < n; ++k) {
    const double r = a->f[ContactBatch::kREff][k], ov = a->f[ContactBatch::kOverlap][k];
    const double history = ov * static_cast<double>(k % 5);
    const double fn = a->f[ContactBatch::kFx][k] * a->f[ContactBatch::kNx][k] +
                      a->f[ContactBatch::kFy][k] * a->f[ContactBatch::kNy][k] +
                      a->f[ContactBatch::kFz][k] * a->f[ContactBatch::kNz][k];
    const double expected = eepa_force(soil.eepa_params, soil.hertz.e_star, r, ov, history);
    const double scale = eepa_k1(soil.eepa_params, r) * std::pow(std::max(ov, history), 1.5);
    EXPECT_NEAR(fn, expected, 1e-12 * scale) << "row " << k;
    pulling += expected < 0.0 ? 1 : 0;
    pushing += expected > 0.0 ? 1 : 0;
    EXPECT_EQ(a->f[ContactBatch::kEepaMax][k], std::max(ov, history));
    if (mixed[k] != &soil) continue;
    for (int field :
         {ContactBatch::kFx, ContactBatch::kFy, ContactBatch::kFz, ContactBatch::kEepaMax,
          ContactBatch::kEepaForce, ContactBatch::kEepaRep, ContactBatch::kActive}) {
      EXPECT_TRUE(same_bits(a->f[field][k], b->f[field][k])) << "row " << k << " field " << field;
    }
  }
  EXPECT_GT(pulling, 0);
  EXPECT_GT(pushing, 0);
}

TEST(ContactBatch, RowsWithoutRollingFrictionSkipItWithTheSameLoads) {
  // Type A with mu_r = 0 declares no type A columns: the batch skips the spin directions and the
  // moments. Against the full arithmetic on the same rows (rolling_a forced on): the same force
  // and spring bits, and the same torque bits once added to a load that starts at +0 (a moment
  // of 0 adds only a signed zero). Row 0 is a head-on contact along x with no spin, whose torque
  // is exactly zero, signed zeros included.
  PairLaw law = make_law(0.0, false, RollingModel::standard);
  law.rolling.friction = 0.0;
  derive_pair_law(law);
  ASSERT_FALSE(law.traits.needs(kColumnsRollingA));
  const std::size_t n = ContactBatch::kCapacity;
  std::vector<const PairLaw*> laws(n, &law);
  auto a = std::make_unique<ContactBatch>();
  fill(*a, laws.data(), n, 11);
  ASSERT_FALSE(a->rolling_a);
  a->f[ContactBatch::kDy][0] = a->f[ContactBatch::kDz][0] = 0.0;
  a->f[ContactBatch::kDx][0] = a->f[ContactBatch::kRi][0] + a->f[ContactBatch::kRj][0] - 1e-5;
  for (int c = 0; c < 3; ++c) {
    a->f[ContactBatch::kDvx + c][0] = c == 0 ? -0.05 : 0.0;
    a->f[ContactBatch::kWix + c][0] = a->f[ContactBatch::kWjx + c][0] = 0.0;
    a->f[ContactBatch::kXix + c][0] = 0.0;
  }
  batch_pair_geometry(*a);
  auto b = std::make_unique<ContactBatch>(*a);
  b->rolling_a = true;
  batch_spin_directions(*b);
  batch_hertz_mindlin(*a, 1e-5);
  batch_hertz_mindlin(*b, 1e-5);
  for (std::size_t k = 0; k < n; ++k) {
    for (int field : {ContactBatch::kFx, ContactBatch::kFy, ContactBatch::kFz, ContactBatch::kXix,
                      ContactBatch::kXiy, ContactBatch::kXiz}) {
      EXPECT_TRUE(same_bits(a->f[field][k], b->f[field][k])) << "row " << k << " field " << field;
    }
    for (int field : {ContactBatch::kTix, ContactBatch::kTiy, ContactBatch::kTiz,
                      ContactBatch::kTjx, ContactBatch::kTjy, ContactBatch::kTjz}) {
      EXPECT_TRUE(same_bits(0.0 + a->f[field][k], 0.0 + b->f[field][k]))
          << "row " << k << " field " << field;
    }
    EXPECT_EQ(a->f[ContactBatch::kRollMi][k], 0.0);
    EXPECT_EQ(a->f[ContactBatch::kRollMj][k], 0.0);
  }
  EXPECT_EQ(a->f[ContactBatch::kTiy][0], 0.0);  // the head-on row has no torque
  EXPECT_NE(a->f[ContactBatch::kTix][1], 0.0);  // the others do
}

TEST(ContactBatch, LimiterRowsInAMixedBatch) {
  // The force stage fills the rolling limiter's caps only for rows with the limiter; in a mixed
  // batch fill_laws gives the other rows no cap. Every row must give the bits it gives in a
  // batch of its own law alone, whatever a previous batch left in the cap fields.
  const PairLaw plain = make_law(0.0, false, RollingModel::standard);
  PairLaw capped = plain;
  capped.rolling.limiter = true;
  derive_pair_law(capped);
  const std::size_t n = ContactBatch::kCapacity;
  std::vector<const PairLaw*> only_plain(n, &plain), only_capped(n, &capped), mixed(n, &plain);
  for (std::size_t k = 0; k < n; k += 2) mixed[k] = &capped;
  auto a = std::make_unique<ContactBatch>(), c = std::make_unique<ContactBatch>(),
       m = std::make_unique<ContactBatch>();
  fill(*a, only_plain.data(), n, 3);
  fill(*c, only_capped.data(), n, 3);
  fill(*m, mixed.data(), n, 3);
  constexpr double kCap = 1e-9;  // N m, well below the rolling torques (~4e-6 N m)
  for (std::size_t k = 0; k < n; ++k) {
    c->f[ContactBatch::kLimitI][k] = c->f[ContactBatch::kLimitJ][k] = kCap;
    const bool has = mixed[k] == &capped;
    // A cap of 0 on a plain row would zero its rolling torque: fill_laws must replace it.
    m->f[ContactBatch::kLimitI][k] = m->f[ContactBatch::kLimitJ][k] = has ? kCap : 0.0;
  }
  c->limiter = m->limiter = true;
  fill_laws(*m);
  batch_hertz_mindlin(*a, 1e-5);
  batch_hertz_mindlin(*c, 1e-5);
  batch_hertz_mindlin(*m, 1e-5);
  int capped_differ = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const ContactBatch& alone = mixed[k] == &capped ? *c : *a;
    for (int field :
         {ContactBatch::kFx, ContactBatch::kFy, ContactBatch::kFz, ContactBatch::kTix,
          ContactBatch::kTiy, ContactBatch::kTiz, ContactBatch::kTjx, ContactBatch::kTjy,
          ContactBatch::kTjz, ContactBatch::kXix, ContactBatch::kXiy, ContactBatch::kXiz}) {
      EXPECT_TRUE(same_bits(alone.f[field][k], m->f[field][k]))
          << "row " << k << " field " << field;
    }
    capped_differ += c->f[ContactBatch::kTix][k] != a->f[ContactBatch::kTix][k] ? 1 : 0;
  }
  EXPECT_EQ(capped_differ, static_cast<int>(n)) << "the cap should bind on every capped row";
}

}  // namespace
}  // namespace clod
