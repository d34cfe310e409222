// Rigid clumps (MODELS.md section 5) and particle factories (section 8) in the engine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/factory.hpp"
#include "engine/simulation.hpp"
#include "scenario_fixtures.hpp"

namespace clod {
namespace {

using test::add_particle;
using test::one_material;

int add_template(Scenario& sc, const std::string& name, const std::vector<SphereSpec>& spheres) {
  TemplateSpec t;
  t.name = name;
  t.material = 0;
  t.spheres = spheres;
  sc.templates.push_back(t);
  return static_cast<int>(sc.templates.size()) - 1;
}

Vec3 euler_rhs(const Vec3& w, const Vec3& inertia) {
  // I dw/dt = (I w) x w (torque-free, body frame).
  const Vec3 c = cross(cmul(inertia, w), w);
  return {c.x / inertia.x, c.y / inertia.y, c.z / inertia.z};
}

// A torque-free asymmetric clump spinning about a non-principal axis: |L| and the kinetic energy
// are kept to 1e-6 over 100,000 steps, and the body-frame angular velocity follows Euler's
// equations (reference: RK4 with a 10 x smaller step).
TEST(Clumps, TorqueFreeAsymmetricBodyKeepsAngularMomentumAndEnergy) {
  Scenario sc = one_material(0.5, 0.0);
  sc.simulation.gravity = {0, 0, 0};
  sc.simulation.time_step = 1e-5;
  const int t = add_template(
      sc, "odd",
      {{Vec3{0, 0, 0}, 0.010}, {Vec3{0.012, 0, 0}, 0.006}, {Vec3{0, 0.008, 0.003}, 0.005}});
  add_particle(sc, t, {0, 0, 0}, {0, 0, 0}, {3.0, 7.0, -5.0});
  Simulation sim(sc);
  const BodyStore& b = sim.bodies();
  const Vec3 inertia = b.inertia[0];
  ASSERT_GT(std::fabs(inertia.x - inertia.y), 0.05 * inertia.x);  // asymmetric
  ASSERT_GT(std::fabs(inertia.y - inertia.z), 0.05 * inertia.y);
  const Vec3 L0 = b.angular_momentum[0];
  const double e0 = sim.kinetic_energy();
  Vec3 wb = rotate_inverse(b.orientation[0], b.angular_velocity[0]);
  double worst_l = 0.0, worst_e = 0.0;
  const int steps = 100000;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    if (k % 100 == 99) {
      const Vec3 L = rotate(b.orientation[0],
                            cmul(inertia, rotate_inverse(b.orientation[0], b.angular_velocity[0])));
      worst_l = std::max(worst_l, std::fabs(norm(L) - norm(L0)) / norm(L0));
      worst_l = std::max(worst_l, norm(L - L0) / norm(L0));
      worst_e = std::max(worst_e, std::fabs(sim.kinetic_energy() - e0) / e0);
    }
  }
  // Reference for the body-frame angular velocity.
  const double h = 1e-6;
  for (int k = 0; k < steps * 10; ++k) {
    const Vec3 k1 = euler_rhs(wb, inertia), k2 = euler_rhs(wb + 0.5 * h * k1, inertia),
               k3 = euler_rhs(wb + 0.5 * h * k2, inertia), k4 = euler_rhs(wb + h * k3, inertia);
    wb += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const Vec3 wb_sim = rotate_inverse(b.orientation[0], b.angular_velocity[0]);
  std::printf(
      "torque-free clump: |L| and L drift %.2e, energy drift %.2e, w_body error %.2e "
      "(|w| dt = %.1e)\n",
      worst_l, worst_e, norm(wb_sim - wb) / norm(wb), norm(wb) * 1e-5);
  EXPECT_LT(worst_l, 1e-6);
  EXPECT_LT(worst_e, 1e-6);
  EXPECT_LT(norm(wb_sim - wb) / norm(wb), 1e-4);
  // It did tumble: the body-frame angular velocity changed direction.
  EXPECT_LT(dot(normalized(wb), normalized(Vec3{3.0, 7.0, -5.0})), 0.999);
}

TEST(Clumps, BodyMassAndSpheresFollowTheTemplate) {
  Scenario sc = one_material(0.5, 0.0);
  sc.simulation.time_step = 1e-5;
  const int t =
      add_template(sc, "pair", {{Vec3{0.0005, 0, 0}, 0.002}, {Vec3{-0.0005, 0, 0}, 0.002}});
  add_particle(sc, t, {0.1, 0.2, 0.3});
  Simulation sim(sc);
  const double r = 0.002, d = 0.001;
  const double v =
      2 * 4.0 / 3.0 * M_PI * r * r * r - M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  EXPECT_NEAR(sim.bodies().mass[0], sc.materials[0].density * v,
              1e-5 * sc.materials[0].density * v);
  ASSERT_EQ(sim.spheres().size(), 2u);
  EXPECT_NEAR(norm(sim.spheres().position[0] - Vec3{0.1005, 0.2, 0.3}), 0.0, 1e-15);
  EXPECT_EQ(sim.pairs().size(), 0u);  // no pair inside one clump
}

// A 2-sphere clump dropped tilted and spinning onto a plane (friction 0.5, rolling friction 0.05)
// comes to rest lying flat (both spheres on the plane), and its energy (kinetic + gravitational +
// normal Hertz + tangential spring) never grows from one step to the next by more than 1e-9 of the
// initial energy: the largest one-step "gain" measured is 1.4e-10 at dt = 1e-5 s and 1e-11 at
// dt = 2e-6 s, the O(dt^2) difference of energies read at staggered times, not a source. (Without
// the tangential spring's energy the bookkeeping shows 7e-8: that energy is stored, not made.)
TEST(Clumps, TwoSphereClumpDroppedOnPlaneRestsFlatWithoutEnergyGain) {
  Scenario sc = one_material(0.3, 0.5, 0.05, 1.0e7, 2500.0, 0.3);
  sc.simulation.time_step = 1e-5;
  const int t = add_template(sc, "pair", {{Vec3{0.002, 0, 0}, 0.002}, {Vec3{-0.002, 0, 0}, 0.002}});
  test::add_geometry(sc, "floor", PlaneSpec{{0, 0, 0}, {0, 0, 1}});
  ParticleSpec p;
  p.template_index = t;
  p.position = {0, 0, 0.01};
  p.velocity = {0.05, 0, 0};
  p.angular_velocity = {1.0, 2.0, 0.5};
  const double tilt = 0.5;  // rad about y
  p.orientation = {std::cos(0.5 * tilt), 0, std::sin(0.5 * tilt), 0};
  sc.particles.push_back(p);
  Simulation sim(sc);
  const double g = 9.81;
  // The tangential springs store energy too: k_t |xi|^2 / 2 with k_t = 8 G* sqrt(R* delta).
  const double g_star = sim.laws()(0, 0).hertz.g_star;
  auto spring_energy = [&] {
    double e = 0.0;
    const WallPairs& w = sim.wall_pairs();
    for (std::size_t s = 0; s < sim.spheres().size(); ++s) {
      for (std::int32_t k = w.begin[s]; k < w.begin[s + 1]; ++k) {
        if (!w.active[static_cast<std::size_t>(k)]) continue;
        const double r = sim.spheres().radius[s];
        const double delta = r - sim.spheres().position[s].z;
        if (delta <= 0.0) continue;
        e += 0.5 * 8.0 * g_star * std::sqrt(r * delta) *
             norm2(w.tangential[static_cast<std::size_t>(k)]);
      }
    }
    return e;
  };
  auto energy = [&] {
    return sim.kinetic_energy() + sim.bodies().mass[0] * g * sim.bodies().position[0].z +
           sim.elastic_energy() + spring_energy();
  };
  const double e0 = energy();
  double prev = e0, worst_gain = 0.0;
  const int steps = 60000;  // 0.6 s
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const double e = energy();
    worst_gain = std::max(worst_gain, (e - prev) / e0);
    prev = e;
  }
  const Vec3 axis = rotate(sim.bodies().orientation[0], Vec3{1, 0, 0});
  std::printf(
      "clump drop: largest one-step energy gain %.3e of E0, final axis z %.2e, final "
      "KE %.2e J, contacts %lld, z %.6f m\n",
      worst_gain, axis.z, sim.kinetic_energy(), static_cast<long long>(sim.contact_count()),
      sim.bodies().position[0].z);
  EXPECT_LE(worst_gain, 1e-9);
  EXPECT_LT(std::fabs(axis.z), 1e-3);  // lying flat: the long axis horizontal
  EXPECT_EQ(sim.contact_count(), 2);   // both spheres on the plane
  EXPECT_LT(sim.kinetic_energy(), 1e-9 * e0);
  EXPECT_NEAR(sim.bodies().position[0].z, 0.002, 1e-4);
}

double truncated_normal_cdf(double x, double mu, double sd, double lo, double hi) {
  auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double a = phi((lo - mu) / sd), b = phi((hi - mu) / sd);
  return std::clamp((phi((x - mu) / sd) - a) / (b - a), 0.0, 1.0);
}

// The drawn scales of 5000 particles against the study's truncated normal: Kolmogorov-Smirnov.
TEST(Factories, ScalesPassKolmogorovSmirnovAgainstTruncatedNormal) {
  SizeSpec s;
  s.distribution = SizeDistribution::normal;
  s.mean = 0.98;
  s.std = 0.379;
  s.min = 0.827;
  s.max = 1.25;
  const int n = 5000;
  std::vector<double> x;
  for (int i = 0; i < n; ++i) {
    CounterRng rng(7, factory_stream(0, i, FactoryDraw::size));
    x.push_back(draw_scale(s, rng));
  }
  std::sort(x.begin(), x.end());
  double d = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f = truncated_normal_cdf(x[static_cast<std::size_t>(i)], 0.98, 0.379, 0.827, 1.25);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  const double critical = 1.628 / std::sqrt(static_cast<double>(n));  // alpha = 0.01
  std::printf("KS statistic %.4f (critical %.4f at alpha 0.01, n = %d)\n", d, critical, n);
  EXPECT_LT(d, critical);
  EXPECT_GE(x.front(), 0.827);
  EXPECT_LE(x.back(), 1.25);
  // A plain (untruncated) normal would fail the same test: the test can fail.
  double d_plain = 0.0;
  for (int i = 0; i < n; ++i) {
    const double f =
        0.5 * std::erfc(-(x[static_cast<std::size_t>(i)] - 0.98) / 0.379 / std::sqrt(2.0));
    d_plain =
        std::max({d_plain, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  EXPECT_GT(d_plain, critical);
}

// A mass basis weights the number distribution by 1/s^3: small scales become more frequent.
TEST(Factories, MassBasisShiftsNumbersToSmallScales) {
  SizeSpec s;
  s.distribution = SizeDistribution::uniform;
  s.min = 0.5;
  s.max = 1.0;
  SizeSpec m = s;
  m.by_mass = true;
  const int n = 20000;
  double sum_n = 0.0, sum_m = 0.0, mass_lo = 0.0, mass_all = 0.0;
  for (int i = 0; i < n; ++i) {
    CounterRng a(3, factory_stream(0, i, FactoryDraw::size)),
        b(3, factory_stream(1, i, FactoryDraw::size));
    sum_n += draw_scale(s, a);
    const double x = draw_scale(m, b);
    sum_m += x;
    mass_all += x * x * x;
    if (x < 0.75) mass_lo += x * x * x;
  }
  EXPECT_NEAR(sum_n / n, 0.75, 0.01);
  // Number density ~ 1/s^3 on [0.5, 1]: mean = int s^-2 / int s^-3 = 1 / 1.5 = 0.6667.
  EXPECT_NEAR(sum_m / n, 2.0 / 3.0, 0.01);
  // The mass is uniform in s: half of it below the middle.
  EXPECT_NEAR(mass_lo / mass_all, 0.5, 0.02);
}

// Lognormal: the mean and standard deviation given are those of the scale itself.
TEST(Factories, LognormalHasTheGivenMeanAndDeviation) {
  SizeSpec s;
  s.distribution = SizeDistribution::lognormal;
  s.mean = 1.2;
  s.std = 0.17;
  const int n = 40000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    CounterRng rng(5, factory_stream(2, i, FactoryDraw::size));
    const double x = draw_scale(s, rng);
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 1.2, 4.0 * 0.17 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.17, 0.005);
}

// Region points keep the whole bounding sphere inside a box, a cylinder and a rectangle.
TEST(Factories, RegionPointsStayInside) {
  const CylinderSpec cyl{{0.1, 0.2, 0.3}, normalized(Vec3{1, 1, 0}), 0.05, 0.2};
  const BoxSpec box{{0, 0, 0}, {0.3, 0.05, 0.1}, true};
  RectangleSpec rect;
  rect.center = {0.15, 0.025, 0.1};
  rect.size_u = 0.295;
  rect.size_v = 0.045;
  rect.normal = {0, 0, -1};
  const double reach = 0.004;
  double worst_c = -1.0, worst_b = -1.0, worst_r = -1.0;
  for (int i = 0; i < 20000; ++i) {
    const double u[3] = {random_uniform(1, 9, 3 * i), random_uniform(1, 9, 3 * i + 1),
                         random_uniform(1, 9, 3 * i + 2)};
    Vec3 x;
    ASSERT_TRUE(region_point(cyl, reach, u, x));
    const Vec3 w = x - cyl.center;
    const double z = dot(w, cyl.axis), rho = norm(w - z * cyl.axis);
    worst_c =
        std::max({worst_c, rho + reach - cyl.radius, std::fabs(z) + reach - 0.5 * cyl.length});
    ASSERT_TRUE(region_point(box, reach, u, x));
    worst_b = std::max({worst_b, box.min.x + reach - x.x, x.x + reach - box.max.x,
                        box.min.y + reach - x.y, x.y + reach - box.max.y, box.min.z + reach - x.z,
                        x.z + reach - box.max.z});
    ASSERT_TRUE(region_point(rect, reach, u, x));
    worst_r = std::max({worst_r, std::fabs(x.z - 0.1), std::fabs(x.x - 0.15) + reach - 0.1475,
                        std::fabs(x.y - 0.025) + reach - 0.0225});
  }
  EXPECT_LE(worst_c, 1e-15);
  EXPECT_LE(worst_b, 1e-15);
  EXPECT_LE(worst_r, 1e-15);
  const double mid[3] = {0.5, 0.5, 0.5};
  Vec3 unused;
  EXPECT_FALSE(region_point(box, 0.03, mid, unused));  // 50 mm wide: no room for a 60 mm sphere
  EXPECT_DOUBLE_EQ(region_capacity(box), 0.025);
}

TEST(Factories, PlanDeliversTheMassWithinHalfAParticle) {
  Scenario sc = one_material(0.5, 0.0);
  sc.materials[0].density = 1300;
  const int t2 =
      add_template(sc, "long2", {{Vec3{0.0005, 0, 0}, 0.002}, {Vec3{-0.0005, 0, 0}, 0.002}});
  const int t3 = add_template(sc, "triple3",
                              {{Vec3{0, 0, 0}, 0.002},
                               {Vec3{-0.00071, 0.00041, 0}, 0.002},
                               {Vec3{-0.00071, -0.00041, 0}, 0.002}});
  GeometrySpec box;
  box.name = "bin";
  box.shape = BoxSpec{{0, 0, 0}, {0.3, 0.05, 0.1}, true};
  sc.geometries.push_back(box);
  FactorySpec f;
  f.region = 0;
  f.templates = {t2, t3};
  f.fractions = {0.5, 0.5};
  f.total_mass = 0.55;
  f.size.distribution = SizeDistribution::normal;
  f.size.mean = 0.98;
  f.size.std = 0.379;
  f.size.min = 0.827;
  f.size.max = 1.25;
  sc.factories.push_back(f);
  std::vector<TemplateMass> masses;
  for (const TemplateSpec& t : sc.templates) masses.push_back(template_mass(t.spheres));
  const FactoryPlan plan = plan_factory(sc, masses, 0);
  double heaviest = 0.0;
  std::int64_t n2 = 0;
  for (const PlannedParticle& p : plan.particles) {
    heaviest = std::max(heaviest, p.mass);
    n2 += p.template_index == t2;
  }
  EXPECT_LE(std::fabs(plan.mass - 0.55), 0.5 * heaviest);
  const double frac = static_cast<double>(n2) / static_cast<double>(plan.particles.size());
  EXPECT_NEAR(frac, 0.5, 3.0 * std::sqrt(0.25 / static_cast<double>(plan.particles.size())));
  // The same seed plans the same particles; another seed others.
  const FactoryPlan again = plan_factory(sc, masses, 0);
  EXPECT_EQ(again.mass, plan.mass);
  sc.simulation.seed = 2;
  EXPECT_NE(plan_factory(sc, masses, 0).mass, plan.mass);
}

}  // namespace
}  // namespace clod
