#include "engine/factory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace clod {

std::uint64_t factory_stream(int factory, std::int64_t index, FactoryDraw purpose) {
  // Distinct for every (factory < 2^20, index < 2^42, purpose < 2).
  return (static_cast<std::uint64_t>(factory + 1) << 43) ^
         (static_cast<std::uint64_t>(index) << 1) ^ static_cast<std::uint64_t>(purpose);
}

namespace {

double draw_raw(const SizeSpec& s, CounterRng& rng, double log_shift) {
  switch (s.distribution) {
    case SizeDistribution::fixed:
      return s.value;
    case SizeDistribution::uniform:
      return s.min + (s.max - s.min) * rng.uniform();
    case SizeDistribution::normal:
      return s.mean + s.std * rng.normal();
    case SizeDistribution::lognormal: {
      // Mean and standard deviation of the scale itself: sigma^2 = ln(1 + (std/mean)^2),
      // mu = ln(mean) - sigma^2 / 2.
      const double cv = s.std / s.mean;
      const double sigma2 = std::log1p(cv * cv);
      const double mu = std::log(s.mean) - 0.5 * sigma2 + log_shift * sigma2;
      return std::exp(mu + std::sqrt(sigma2) * rng.normal());
    }
  }
  return s.value;
}

bool inside(const SizeSpec& s, double x) {
  if (!(x > 0.0)) {
    return false;
  }
  if (s.min > 0.0 && x < s.min) {
    return false;
  }
  if (s.max > 0.0 && x > s.max) {
    return false;
  }
  return true;
}

}  // namespace

double draw_scale(const SizeSpec& s, CounterRng& rng) {
  if (s.distribution == SizeDistribution::fixed) {
    return s.value;
  }
  // A mass basis: the number density is the mass density over s^3. A lognormal without a lower
  // cap stays lognormal with mu - 3 sigma^2 (exact); otherwise accept with (min / s)^3.
  const bool exact_shift = s.by_mass && s.distribution == SizeDistribution::lognormal && s.min <= 0;
  const double log_shift = exact_shift ? -3.0 : 0.0;
  const bool reject_mass = s.by_mass && !exact_shift;
  for (int k = 0; k < 10000000; ++k) {
    const double x = draw_raw(s, rng, log_shift);
    if (!inside(s, x)) {
      continue;  // truncation by re-drawing: no spikes at the caps
    }
    if (reject_mass) {
      const double r = s.min / x;
      if (rng.uniform() >= r * r * r) {
        continue;
      }
    }
    return x;
  }
  throw std::runtime_error("size distribution: no scale accepted in 1e7 draws");
}

FactoryPlan plan_factory(const Scenario& sc, const std::vector<TemplateMass>& masses, int f) {
  const FactorySpec& spec = sc.factories[static_cast<std::size_t>(f)];
  FactoryPlan plan;
  double fraction_sum = 0.0;
  for (double x : spec.fractions) {
    fraction_sum += x;
  }
  for (std::int64_t i = 0;; ++i) {
    if (spec.count > 0 && i >= spec.count) {
      break;
    }
    CounterRng rng(sc.simulation.seed, factory_stream(f, i, FactoryDraw::size));
    const double u = rng.uniform() * fraction_sum;
    std::size_t pick = 0;
    double acc = 0.0;
    for (std::size_t k = 0; k < spec.fractions.size(); ++k) {
      acc += spec.fractions[k];
      pick = k;
      if (u < acc && spec.fractions[k] > 0.0) {
        break;
      }
    }
    PlannedParticle p;
    p.template_index = spec.templates[pick];
    p.scale = draw_scale(spec.size, rng);
    const TemplateSpec& t = sc.templates[static_cast<std::size_t>(p.template_index)];
    const double density = sc.materials[static_cast<std::size_t>(t.material)].density;
    p.mass = density * masses[static_cast<std::size_t>(p.template_index)].volume * p.scale *
             p.scale * p.scale;
    if (spec.total_mass > 0.0 && plan.mass + 0.5 * p.mass > spec.total_mass) {
      break;
    }
    plan.mass += p.mass;
    plan.particles.push_back(p);
    if (spec.total_mass <= 0.0 && spec.count <= 0) {
      break;  // unreachable: the parser requires one
    }
  }
  return plan;
}

bool region_point(const ShapeSpec& region, double reach, const double u[3], Vec3& out) {
  if (const auto* b = std::get_if<BoxSpec>(&region)) {
    const Vec3 lo = b->min + Vec3{reach, reach, reach}, hi = b->max - Vec3{reach, reach, reach};
    if (hi.x < lo.x || hi.y < lo.y || hi.z < lo.z) {
      return false;
    }
    out = {lo.x + u[0] * (hi.x - lo.x), lo.y + u[1] * (hi.y - lo.y), lo.z + u[2] * (hi.z - lo.z)};
    return true;
  }
  if (const auto* c = std::get_if<CylinderSpec>(&region)) {
    const double rr = c->radius - reach, hl = 0.5 * c->length - reach;
    if (rr < 0.0 || hl < 0.0) {
      return false;
    }
    const Vec3 a = normalized(c->axis);
    const Vec3 helper = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 e1 = normalized(cross(a, helper)), e2 = cross(a, e1);
    const double rho = rr * std::sqrt(u[0]), phi = 2.0 * M_PI * u[1];
    out = c->center + rho * std::cos(phi) * e1 + rho * std::sin(phi) * e2 +
          (2.0 * u[2] - 1.0) * hl * a;
    return true;
  }
  if (const auto* r = std::get_if<RectangleSpec>(&region)) {
    const double hu = 0.5 * r->size_u - reach, hv = 0.5 * r->size_v - reach;
    if (hu < 0.0 || hv < 0.0) {
      return false;
    }
    Vec3 eu, ev;
    rectangle_axes(*r, eu, ev);
    out = r->center + (2.0 * u[0] - 1.0) * hu * eu + (2.0 * u[1] - 1.0) * hv * ev;
    return true;
  }
  return false;
}

double region_capacity(const ShapeSpec& region) {
  if (const auto* b = std::get_if<BoxSpec>(&region)) {
    const Vec3 d = b->max - b->min;
    return 0.5 * std::min({d.x, d.y, d.z});
  }
  if (const auto* c = std::get_if<CylinderSpec>(&region)) {
    return std::min(c->radius, 0.5 * c->length);
  }
  if (const auto* r = std::get_if<RectangleSpec>(&region)) {
    return 0.5 * std::min(r->size_u, r->size_v);
  }
  return 0.0;
}

void region_bounds(const ShapeSpec& region, Vec3& lo, Vec3& hi) {
  lo = hi = Vec3{};
  if (const auto* b = std::get_if<BoxSpec>(&region)) {
    lo = b->min;
    hi = b->max;
  } else if (const auto* c = std::get_if<CylinderSpec>(&region)) {
    const Vec3 a = normalized(c->axis);
    auto ext = [&](double ai) {
      return std::fabs(ai) * 0.5 * c->length + c->radius * std::sqrt(std::max(0.0, 1.0 - ai * ai));
    };
    const Vec3 e{ext(a.x), ext(a.y), ext(a.z)};
    lo = c->center - e;
    hi = c->center + e;
  } else if (const auto* r = std::get_if<RectangleSpec>(&region)) {
    Vec3 eu, ev;
    rectangle_axes(*r, eu, ev);
    const Vec3 e{std::fabs(eu.x) * 0.5 * r->size_u + std::fabs(ev.x) * 0.5 * r->size_v,
                 std::fabs(eu.y) * 0.5 * r->size_u + std::fabs(ev.y) * 0.5 * r->size_v,
                 std::fabs(eu.z) * 0.5 * r->size_u + std::fabs(ev.z) * 0.5 * r->size_v};
    lo = r->center - e;
    hi = r->center + e;
  }
}

Quat random_rotation(double u1, double u2, double u3) {
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const double t2 = 2.0 * M_PI * u2, t3 = 2.0 * M_PI * u3;
  return normalized(Quat{b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)});
}

int PlacementGrid::clampi(double v, int n) {
  const auto k = static_cast<long long>(std::floor(v));
  return static_cast<int>(std::clamp<long long>(k, 0, n - 1));
}

void PlacementGrid::reset(const Vec3& lo, const Vec3& hi, double cell) {
  lo_ = lo;
  const Vec3 span = hi - lo;
  // At most about 2^21 cells: grow the cell where the region is huge compared with the spheres.
  for (;;) {
    const double n = (std::floor(span.x / cell) + 1) * (std::floor(span.y / cell) + 1) *
                     (std::floor(span.z / cell) + 1);
    if (n <= 2.1e6) {
      break;
    }
    cell *= 1.25;
  }
  cell_ = cell;
  nx_ = static_cast<int>(std::floor(span.x / cell)) + 1;
  ny_ = static_cast<int>(std::floor(span.y / cell)) + 1;
  nz_ = static_cast<int>(std::floor(span.z / cell)) + 1;
  const auto total = static_cast<std::size_t>(nx_) * ny_ * nz_;
  if (cells_.size() < total) {
    cells_.resize(total);
  }
  for (std::size_t c = 0; c < total; ++c) {
    cells_[c].clear();
  }
}

void PlacementGrid::insert(const Vec3& x, std::int32_t item) {
  const int i = clampi((x.x - lo_.x) / cell_, nx_), j = clampi((x.y - lo_.y) / cell_, ny_),
            k = clampi((x.z - lo_.z) / cell_, nz_);
  cells_[(static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) +
          static_cast<std::size_t>(j)) *
             static_cast<std::size_t>(nx_) +
         static_cast<std::size_t>(i)]
      .push_back(item);
}

std::string FactoryReport::shortfall(double end_time) const {
  if (placed >= planned) {
    return "";
  }
  const std::int64_t pending = planned - placed - failed;
  std::string why;
  if (failed > 0) {
    why = fmt::format("{} found no free place in {} tries each (region full or blocked)", failed,
                      max_attempts);
  }
  if (pending > 0) {
    why += fmt::format(
        "{}{} were not yet due when the run ended at t = {:.6g} s (rate too low for "
        "the duration)",
        why.empty() ? "" : "; ", pending, end_time);
  }
  return fmt::format("factory '{}': placed {} of {} particles ({:.6g} of {:.6g} kg): {}", name,
                     placed, planned, placed_mass, planned_mass, why);
}

}  // namespace clod
