// The EEPA normal contact (contact/eepa.hpp, docs/contact-models.md) against its closed forms:
// the branches of a load-unload-reload cycle, the permanent overlap, the pull-off and the energy
// lost per cycle.
#include "contact/eepa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace clod {
namespace {

struct Case {
  double e_star, r_eff, plasticity, n, chi, f0, gamma;
};

// Soil-like and stiffer grains, linear and Hertzian branches, with and without adhesion.
const std::vector<Case> kCases = {{1.6e8, 1.0e-3, 0.5, 1.5, 1.5, 0.0, 0.0},
                                  {1.6e8, 1.0e-3, 0.8, 1.5, 1.5, 1e-3, 0.74},
                                  {5.0e7, 2.0e-3, 0.3, 1.0, 1.2, 5e-4, 2.0},
                                  {3.0e9, 5.0e-4, 0.95, 1.8, 2.5, 0.0, 0.05},
                                  {1.6e8, 1.0e-3, 0.0, 1.5, 1.5, 0.0, 0.0}};

double k1_of(const Case& c) { return 4.0 / 3.0 * c.e_star * std::pow(c.r_eff, 2.0 - c.n); }

/// The pair's constants as the pair table makes them (eepa_params: n = chi = 3/2 takes the
/// square-root path, the others std::pow).
EepaParams params(const Case& c) {
  EepaSpec spec;
  spec.plasticity_ratio = c.plasticity;
  spec.slope_exponent = c.n;
  spec.adhesion_exponent = c.chi;
  spec.pull_off_force = c.f0;
  spec.surface_energy = c.gamma;
  return eepa_params(spec, c.e_star);
}

/// The square-root path at n = chi = 3/2 is the same law as the powers: over loading, unloading
/// into the adhesive branch and reloading, with and without adhesion, within 1e-14 of the force
/// scale k1 delta_max^n (a few ulps).
TEST(Eepa, ThreeHalvesPathIsThePowers) {
  for (const Case& c : kCases) {
    const EepaParams fast = params(c);
    if (!fast.three_halves) {
      continue;
    }
    EepaParams slow = fast;
    slow.three_halves = false;
    const double d_max = 0.01 * c.r_eff, scale = k1_of(c) * std::pow(d_max, c.n);
    for (int s = 1; s <= 400; ++s) {
      const double d = d_max * (s <= 200 ? s / 200.0 : 2.0 - s / 200.0 + 1e-3);
      for (const double hist : {0.0, 0.5 * d_max, d_max, 1.5 * d_max}) {
        const EepaContact a = eepa_contact(fast, c.r_eff, d, hist);
        const EepaContact b = eepa_contact(slow, c.r_eff, d, hist);
        EXPECT_NEAR(a.force, b.force, 1e-14 * scale) << "overlap " << d << ", history " << hist;
        EXPECT_NEAR(a.repulsive, b.repulsive, 1e-14 * scale);
        EXPECT_EQ(a.max_overlap, b.max_overlap);
      }
    }
  }
}

/// A cycle: load to `d_max` (the loading branch), unload to zero overlap, reload to `d_max` and
/// beyond; the force at each point against the branch it must be on, from the formulas of the
/// docs written out here.
TEST(Eepa, CycleFollowsTheBranches) {
  for (const Case& c : kCases) {
    const EepaParams p = params(c);
    const double k1 = k1_of(c), k2 = k1 / (1.0 - c.plasticity);
    const double d_max = 0.01 * c.r_eff;
    double hist = 0.0;
    for (int s = 1; s <= 100; ++s) {  // virgin loading: f0 less k1 delta^n
      const double d = d_max * s / 100.0;
      const EepaContact e = eepa_contact(p, c.r_eff, d, hist);
      hist = e.max_overlap;
      EXPECT_NEAR(e.force, -c.f0 + k1 * std::pow(d, c.n), 1e-12 * k1 * std::pow(d_max, c.n));
    }
    EXPECT_EQ(hist, d_max);
    const double dpn = c.plasticity * std::pow(d_max, c.n);
    const double dp = std::pow(dpn, 1.0 / c.n);
    const double amin = std::sqrt(2.0 * c.r_eff * dp);
    const double fmin = std::min(1.5 * M_PI * c.gamma * amin, 0.5 * k2 * dpn);
    const double dmin_n = dpn - fmin / k2;
    const double kadh = fmin > 0.0 ? fmin / std::pow(dmin_n, c.chi / c.n) : 0.0;
    const double scale = k1 * std::pow(d_max, c.n);
    for (int s = 99; s >= 1; --s) {  // unloading: the k2 branch, then the adhesive one
      const double d = d_max * s / 100.0;
      const EepaContact e = eepa_contact(p, c.r_eff, d, hist);
      EXPECT_EQ(e.max_overlap, d_max);
      const double unload = k2 * (std::pow(d, c.n) - dpn);
      const double adhesive = -kadh * std::pow(d, c.chi);
      EXPECT_NEAR(e.force, -c.f0 + std::max(unload, adhesive), 1e-11 * scale) << d;
      EXPECT_LE(e.force, -c.f0 + k1 * std::pow(d, c.n) + 1e-11 * scale);  // below loading
    }
    for (int s = 1; s <= 100; ++s) {  // reloading retraces the unloading branch up to d_max
      const double d = d_max * s / 100.0;
      const EepaContact e = eepa_contact(p, c.r_eff, d, hist);
      const double unload = k2 * (std::pow(d, c.n) - dpn);
      EXPECT_NEAR(e.force, -c.f0 + std::max(unload, -kadh * std::pow(d, c.chi)), 1e-11 * scale);
    }
    const double beyond = 1.2 * d_max;  // past d_max: the loading branch again
    const EepaContact e = eepa_contact(p, c.r_eff, beyond, hist);
    EXPECT_NEAR(e.force, -c.f0 + k1 * std::pow(beyond, c.n), 1e-12 * scale);
    EXPECT_EQ(e.max_overlap, beyond);
  }
}

TEST(Eepa, PermanentOverlapIsLambdaToTheOneOverN) {
  for (const Case& c : kCases) {
    const EepaParams p = params(c);
    const double d_max = 0.02 * c.r_eff;
    const double dp = eepa_plastic_overlap(p, d_max);
    EXPECT_NEAR(dp, std::pow(c.plasticity, 1.0 / c.n) * d_max, 1e-15 * d_max);
    if (c.plasticity == 0.0 || c.gamma > 0.0) {
      continue;  // adhesion pulls the zero of the force below delta_p
    }
    // The unloading branch's force is zero there (with f0 = 0), and positive just above it.
    EXPECT_NEAR(eepa_force(p, c.e_star, c.r_eff, dp, d_max) + c.f0, 0.0,
                1e-12 * k1_of(c) * std::pow(d_max, c.n));
    EXPECT_GT(eepa_force(p, c.e_star, c.r_eff, 1.01 * dp, d_max) + c.f0, 0.0);
  }
}

/// The most attractive force on unloading is -(f0 + f_min), reached where the two branches meet.
TEST(Eepa, PullOffIsF0PlusTheAdhesiveTerm) {
  for (const Case& c : kCases) {
    const EepaParams p = params(c);
    const double d_max = 0.01 * c.r_eff;
    const double k2 = k1_of(c) / (1.0 - c.plasticity);
    const double dpn = c.plasticity * std::pow(d_max, c.n);
    const double dp = std::pow(dpn, 1.0 / c.n);
    const double fmin =
        std::min(1.5 * M_PI * c.gamma * std::sqrt(2.0 * c.r_eff * dp), 0.5 * k2 * dpn);
    EXPECT_NEAR(eepa_pull_off(p, c.r_eff, d_max), c.f0 + fmin, 1e-12 * (c.f0 + fmin + 1e-30));
    double least = 0.0;
    for (int s = 1; s < 20000; ++s) {
      least = std::min(least, eepa_force(p, c.e_star, c.r_eff, d_max * s / 20000.0, d_max));
    }
    // Sampled every d_max/20000: the minimum is found to well within 1e-3 of the pull-off.
    EXPECT_NEAR(-least, c.f0 + fmin, 1e-3 * (c.f0 + fmin) + 1e-15);
  }
}

/// Work done on the contact over load to d_max and unload to zero overlap, by the trapezoid rule
/// on the law, against the closed form: loading k1 d^{n+1}/(n+1); the unloading branch gives
/// back k2 [(d_max^{n+1} - d_p^{n+1})/(n+1) - d_p^n (d_max - d_p)] when there is no adhesion, and
/// f0 costs nothing over a closed cycle of overlap.
TEST(Eepa, EnergyLostPerCycleIsTheLoopArea) {
  for (const Case& c : kCases) {
    if (c.gamma > 0.0) {
      continue;  // the adhesive branch has no closed-form area in general
    }
    const EepaParams p = params(c);
    const double k1 = k1_of(c), k2 = k1 / (1.0 - c.plasticity);
    const double d_max = 0.01 * c.r_eff;
    const int steps = 200000;
    double hist = 0.0, work = 0.0;
    auto leg = [&](double from, double to) {
      double f_prev = eepa_contact(p, c.r_eff, from, hist).force;
      for (int s = 1; s <= steps; ++s) {
        const double d = from + (to - from) * s / steps;
        const EepaContact e = eepa_contact(p, c.r_eff, std::max(d, 1e-300), hist);
        hist = e.max_overlap;
        work += 0.5 * (f_prev + e.force) * (d - (from + (to - from) * (s - 1) / steps));
        f_prev = e.force;
      }
    };
    leg(1e-300, d_max);
    leg(d_max, 1e-300);
    const double dp = std::pow(c.plasticity, 1.0 / c.n) * d_max;
    const double n1 = c.n + 1.0;
    const double loss =
        k1 * std::pow(d_max, n1) / n1 -
        k2 * ((std::pow(d_max, n1) - std::pow(dp, n1)) / n1 - std::pow(dp, c.n) * (d_max - dp));
    const double scale = k1 * std::pow(d_max, n1) / n1;
    // The trapezoid rule's error on the kink at d_p and the curvature: below 1e-6 of the work.
    EXPECT_NEAR(work, loss, 1e-6 * scale) << c.plasticity;
    if (c.plasticity == 0.0) {
      EXPECT_NEAR(work, 0.0, 1e-6 * scale);  // elastic: nothing lost
    }
  }
}

/// With lambda_p = 0, no pull-off and no surface energy, n = 3/2: Hertz's normal force.
TEST(Eepa, ElasticLimitIsHertz) {
  const Case c = kCases.back();
  const EepaParams p = params(c);
  for (const double d : {1e-7, 1e-6, 1e-5}) {
    const double hertz = 4.0 / 3.0 * c.e_star * std::sqrt(c.r_eff) * std::pow(d, 1.5);
    EXPECT_NEAR(eepa_force(p, c.e_star, c.r_eff, d, 0.0), hertz, 1e-12 * hertz);
    EXPECT_NEAR(eepa_force(p, c.e_star, c.r_eff, d, 2.0 * d), hertz, 1e-12 * hertz);
  }
  EXPECT_EQ(eepa_force(p, c.e_star, c.r_eff, 0.0, 1e-5), 0.0);  // out of contact
}

/// The damping and the stiffnesses are Hertz-Mindlin's on a = sqrt(R* delta).
TEST(Eepa, NormalDampingIsHertzMindlins) {
  const double e_star = 1.6e8, a = 1e-4, m = 1e-5, vn = -0.3, damping = 0.7;
  const NormalForce h = hertz_normal(e_star, damping, tension_floor(false), a, 0.0, 0.0, m, vn);
  const NormalForce e = eepa_normal(e_star, damping, tension_floor(false), a, 0.0, 0.0, m, vn);
  EXPECT_EQ(e.force, h.force);
  EXPECT_EQ(e.stiffness, h.stiffness);
  EXPECT_EQ(e.sqrt_sm, h.sqrt_sm);
}

}  // namespace
}  // namespace clod
