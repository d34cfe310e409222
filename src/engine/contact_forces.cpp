#include "engine/contact_forces.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "core/parallel.hpp"
#include "engine/contact_batch.hpp"
#include "engine/contact_rows.hpp"

namespace clod {
namespace contact_rows {

void add_rolling_moments(const ContactBatch& b, const std::int32_t* pair_j, double* roll_out,
                         bool pairs) {
  for (std::size_t k = 0; k < b.size; ++k) {
    if (!b.law[k]->rolling.body_limiter) {
      continue;
    }
    roll_out[b.owner[k]] += b.f[ContactBatch::kRollMi][k];
    if (pairs) {
      roll_out[pair_j[b.index[k]]] += b.f[ContactBatch::kRollMj][k];
    }
  }
}

void set_flags(ContactBatch& b) {
  bool mixed = false;
  unsigned columns = 0;  // the union of the rows' laws' column groups
  const PairLaw* first = b.law[0];
  for (std::size_t k = 0; k < b.size; ++k) {
    const PairLaw* law = b.law[k];
    mixed = mixed || law != first;
    columns |= law->traits.columns;
  }
  const SubmodelTraits rows{0, 0, columns};
  b.mixed = mixed;
  b.limiter = rows.needs(kColumnsLimiter);
  b.extended = rows.needs(kColumnsExtended);
  b.cohesive = rows.needs(kColumnsJkr);
  b.epsd = rows.needs(kColumnsRollingC);
  b.body_limit = rows.needs(kColumnsBodyLimit);
  b.eepa = rows.needs(kColumnsEepa);
  b.rolling_a = rows.needs(kColumnsRollingA);
}

}  // namespace contact_rows

namespace {

using namespace contact_rows;

/// Adds the evaluated pair rows, in row order, to their spheres (i and j) and stores their
/// springs; the largest |F.n| goes to max_out.
void add_pair_loads(const ContactViews& v, const ContactBatch& b, double& max_out) {
  // Local copies of the pointers: those of the views would be reloaded after every store.
  const std::size_t rows = b.size;
  const std::int32_t* const js = v.pj;
  Vec3* const fo = v.f_out;
  Vec3* const to = v.t_out;
  Vec3* const springs = v.pair_history.tangential;
  double fn_max = max_out;
  for (std::size_t k = 0; k < rows; ++k) {
    const std::int32_t p = b.index[k];
    const std::int32_t i = b.owner[k], j = js[p];
    const Vec3 force = get3(b, F::kFx, k);
    fo[i] += force;
    to[i] += get3(b, F::kTix, k);
    fo[j] -= force;
    to[j] += get3(b, F::kTjx, k);
    springs[p] = get3(b, F::kXix, k);
    fn_max = std::max(fn_max, std::fabs(dot(force, get3(b, F::kNx, k))));
  }
  max_out = fn_max;
}

/// Evaluates the collected pair rows and adds them, in row order, to their spheres; empties the
/// batch.
void flush_pairs(const ContactViews& v, ContactBatch& bp, double& max_out) {
  set_flags(bp);
  fill_laws(bp);
  batch_pair_geometry(bp);
  if (!v.single) {
    // Clumps: the rolling lever is the distance from the body's centre of mass to the contact;
    // the offsets are gathered here and the levers computed in a vectorised pass.
    for (std::size_t k = 0; k < bp.size; ++k) {
      const std::int32_t i = bp.owner[k], j = v.pj[bp.index[k]];
      put3(bp, F::kDix, k, v.d[i]);
      put3(bp, F::kDjx, k, v.d[j]);
    }
    batch_clump_levers(bp);
  }
  if (bp.rolling_a) {
    batch_spin_directions(bp);
  }
  batch_hertz_mindlin(bp, v.hdt);
  add_pair_loads(v, bp, max_out);
  if (bp.body_limit) {
    add_rolling_moments(bp, v.pj, v.roll_out, /*pairs=*/true);
  }
  if (bp.extended) {
    // Beyond the JKR cut-off a row is no contact (its outputs are zero); type C springs.
    for (std::size_t k = 0; k < bp.size; ++k) {
      const std::int32_t p = bp.index[k];
      v.active[p] = bp.f[F::kActive][k] != 0.0 ? 1 : 0;
      v.pair_history.rolling[p] = get3(bp, F::kMkx, k);
    }
  }
  if (bp.eepa) {  // the largest overlaps (0 on the other rows)
    for (std::size_t k = 0; k < bp.size; ++k) {
      v.pair_history.max_overlap[bp.index[k]] = bp.f[F::kEepaMax][k];
    }
  }
  bp.size = 0;
}

/// The extra inputs a uniform batch's law takes (fill_pair_rows<kUniform>), one bit each.
enum FillExtras : int {
  kFillLimiter = 1,
  kFillJkr = 2,
  kFillEpsd = 4,
  kFillEepa = 8,
  kFillAll = 16
};

/// Pair rows of the touching pairs listed: their spheres, velocities, springs and the law's
/// extra inputs (flushed whenever the batch is full). kUniform < 0: each row's law from its
/// spheres' materials. kUniform >= 0: every sphere is of one material (SpherePairs::material),
/// so every row has its law, whose extra inputs are the FillExtras bits of kUniform: a row then
/// reads only its two spheres, its histories and those inputs, with no material lookup (the chain
/// sphere -> material -> law per row) and no branch on the law. Both write the same fields for
/// a row, so the same bits.
template <int kUniform>
void fill_pair_rows(const ContactViews& v, ContactBatch& b, const std::int32_t* listed_pairs,
                    int listed, double& max_out) {
  // Local copies of the arrays: those of the views would be reloaded after every store of a row.
  const std::int32_t* const is = v.pi;
  const std::int32_t* const js = v.pj;
  const SphereHot* const hs = v.hot;
  const SphereSpin* const ss = v.spin;
  const HistoryColumns h = v.pair_history;
  const double* const cbrt_r = v.cbrt_r;
  const Vec3* const inv_i = v.inv_i;
  const PairLaw* const table = v.laws->data();
  const int materials = v.laws->material_count();
  const PairLaw* const uniform = v.uniform_law;
  for (int m = 0; m < listed; ++m) {
    const std::int32_t p = listed_pairs[m];
    const std::int32_t i = is[p], j = js[p];
    const SphereHot& hi = hs[i];
    const SphereHot& hj = hs[j];
    const PairLaw& law =
        kUniform < 0 ? table[static_cast<std::ptrdiff_t>(hi.material) * materials + hj.material]
                     : *uniform;
    auto takes = [&](int extra, bool of_law) {
      return kUniform < 0 ? of_law : (kUniform & extra) != 0;
    };
    if (b.size == ContactBatch::kCapacity) {
      flush_pairs(v, b, max_out);
    }
    const std::size_t k = begin_row(b, p, i, &law);
    put3(b, F::kDx, k, hi.position - hj.position);
    b.f[F::kRi][k] = hi.radius;
    b.f[F::kRj][k] = hj.radius;
    const SphereSpin& wi = ss[i];
    const SphereSpin& wj = ss[j];
    b.f[F::kInvMi][k] = wi.inv_mass;
    b.f[F::kInvMj][k] = wj.inv_mass;
    put3(b, F::kDvx, k, hi.velocity - hj.velocity);
    put3(b, F::kWix, k, wi.angular_velocity);
    put3(b, F::kWjx, k, wj.angular_velocity);
    if (takes(kFillLimiter, law.rolling.limiter)) {  // the other rows of a limiter batch: fill_laws
      b.f[F::kLimitI][k] = v.limit_of(hi.body);
      b.f[F::kLimitJ][k] = v.limit_of(hj.body);
    }
    put3(b, F::kXix, k, h.tangential[p]);
    if (takes(kFillJkr, law.cohesive)) {
      b.f[F::kCbrtR][k] = cbrt_r[p];
    }
    if (takes(kFillEpsd, law.rolling.model == RollingModel::epsd)) {
      put3(b, F::kMkx, k, h.rolling[p]);
      b.f[F::kInvIi][k] = inv_i[hi.body].x;
      b.f[F::kInvIj][k] = inv_i[hj.body].x;
    }
    if (takes(kFillEepa, law.eepa)) {
      b.f[F::kEepaMax][k] = h.max_overlap[p];
    }
  }
}

using FillRows = void (*)(const ContactViews&, ContactBatch&, const std::int32_t*, int, double&);

template <int... kExtras>
constexpr std::array<FillRows, sizeof...(kExtras)> uniform_fills(
    std::integer_sequence<int, kExtras...> /*extras*/) {
  return {fill_pair_rows<kExtras>...};
}

/// The row filler of the views' pairs: the uniform one of their law's extra inputs when every
/// sphere is of one material, else the general one.
FillRows pair_row_filler(const ContactViews& v) {
  static constexpr auto kFills = uniform_fills(std::make_integer_sequence<int, kFillAll>{});
  const PairLaw* law = v.uniform_law;
  if (law == nullptr) {
    return fill_pair_rows<-1>;
  }
  return kFills[(law->rolling.limiter ? kFillLimiter : 0) | (law->cohesive ? kFillJkr : 0) |
                (law->rolling.model == RollingModel::epsd ? kFillEpsd : 0) |
                (law->eepa ? kFillEepa : 0)];
}

/// The sphere pairs of spheres [i0, i1): the touching ones in pair order, evaluated in batches.
/// Two passes over the range's pairs, one flat loop (no loop per sphere, whose exit would be
/// mispredicted for about every sphere): the distance test alone, branch-free, lists the touching
/// pairs (a branch on it would be mispredicted for about every third pair); then every kList of
/// them fill their rows. A pair that leaves contact gets its history reset. kRange: some pair
/// interacts beyond touching (JKR's negative overlaps); without, the test needs no law (the range
/// is 0: r_i + r_j + 0 is r_i + r_j to the bit).
template <bool kRange>
void pair_contacts(const ContactViews& v, ContactBatch& b, std::int64_t i0, std::int64_t i1,
                   double& max_out) {
  constexpr int kList = 256;
  constexpr std::int32_t kPrefetch = 8;
  std::int32_t listed_pairs[kList];
  int listed = 0;
  const std::int32_t* const first = v.pb;
  const std::int32_t* const is = v.pi;
  const std::int32_t* const js = v.pj;
  const SphereHot* const hs = v.hot;
  std::uint8_t* const on = v.active;
  const HistoryColumns h = v.pair_history;
  const PairLaw* const table = v.laws->data();
  const int materials = v.laws->material_count();
  const FillRows fill = pair_row_filler(v);
  b.size = 0;
  const std::int32_t p_end = first[i1];
  for (std::int32_t p = first[i0]; p < p_end; ++p) {
    // The second spheres a few pairs ahead, and this one's spin for its row if it touches: the
    // loop waits on these random reads otherwise (perf: most of its time on the load of hj).
    __builtin_prefetch(&hs[js[std::min(p + kPrefetch, p_end - 1)]]);
    __builtin_prefetch(&v.spin[js[p]]);
    const SphereHot& hi = hs[is[p]];
    const SphereHot& hj = hs[js[p]];
    const double dist2 = norm2(hi.position - hj.position);
    double reach = hi.radius + hj.radius;
    if constexpr (kRange) {
      reach += table[static_cast<std::ptrdiff_t>(hi.material) * materials + hj.material].range;
    }
    const bool touching = !(dist2 >= reach * reach);
    listed_pairs[listed] = p;  // kept only when touching
    listed += touching ? 1 : 0;
    const std::uint8_t was = on[p];
    on[p] = touching ? 1 : 0;  // a JKR row beyond the cut-off is cleared at its flush
    if (was > on[p]) {
      h.reset(static_cast<std::size_t>(p));  // leaves contact
    }
    if (listed == kList) {
      fill(v, b, listed_pairs, listed, max_out);
      listed = 0;
    }
  }
  fill(v, b, listed_pairs, listed, max_out);
  flush_pairs(v, b, max_out);
}

/// One range: its pairs in pair order, then its walls; the pairs' largest |F.n| goes to max_out.
/// An even range (the first phase) first zeroes its spheres and the next range's, which nothing
/// has written this step yet.
void run_range(const ContactViews& v, std::vector<ContactBatch>& scratch, std::int64_t r,
               double& max_out) {
  const std::int64_t i0 = v.range_begin[r], i1 = v.range_begin[r + 1];
  ContactBatch& bp = scratch[2 * static_cast<std::size_t>(omp_get_thread_num())];
  ContactBatch& bw = scratch[2 * static_cast<std::size_t>(omp_get_thread_num()) + 1];
  if (r % 2 == 0) {
    const std::int64_t z1 = r + 2 <= v.ranges ? v.range_begin[r + 2] : i1;
    std::fill(v.f_out + i0, v.f_out + z1, Vec3{});
    std::fill(v.t_out + i0, v.t_out + z1, Vec3{});
    if (v.roll_out != nullptr) {
      std::fill(v.roll_out + i0, v.roll_out + z1, 0.0);
    }
  }
  if (v.any_range) {
    pair_contacts<true>(v, bp, i0, i1, max_out);
  } else {
    pair_contacts<false>(v, bp, i0, i1, max_out);
  }
  wall_contacts(v, bw, i0, i1);
}

/// The raw views of one evaluation; checks that the pair list fits the spheres.
ContactViews views_of(const ForceStage& st) {
  const BodyStore& bodies = *st.bodies;
  SphereStore& spheres = *st.spheres;
  SpherePairs& pairs = *st.pairs;
  WallPairs& walls = *st.walls;
  ContactViews v;
  v.n = static_cast<std::int64_t>(spheres.size());
  v.x = spheres.position.data();
  v.d = spheres.offset.data();
  v.body_w = bodies.angular_velocity.data();
  v.inv_i = bodies.inv_inertia.data();
  v.f_out = spheres.force.data();
  v.t_out = spheres.torque.data();
  if (st.body_rolling_limit) {
    v.roll_out = spheres.rolling_moment.data();  // sized by prepare_contacts, on one thread
  }
  v.hot = spheres.hot.data();
  v.spin = spheres.spin.data();
  v.pb = pairs.begin.data();
  v.pi = pairs.owner.data();
  v.pj = pairs.j.data();
  v.uniform_law = pairs.material >= 0 && pairs.material < st.laws->material_count()
                      ? &(*st.laws)(pairs.material, pairs.material)
                      : nullptr;
  v.active = pairs.active.data();
  v.pair_history = pairs.history();
  v.cbrt_r = pairs.cbrt_r_eff.data();
  v.range_begin = pairs.range_begin.data();
  v.ranges = static_cast<std::int64_t>(pairs.range_begin.size()) - 1;
  if (v.ranges < 1 || v.range_begin[v.ranges] != v.n || pairs.owner.size() != pairs.j.size()) {
    throw std::logic_error("evaluate_contacts: the pair list was not built for these spheres");
  }
  v.walls = &walls;
  v.wb = walls.begin.data();
  v.wp = walls.primitive.data();
  v.wactive = walls.active.data();
  v.wall_history = walls.history();
  v.wforce = walls.force.data();
  v.wpoint = walls.point.data();
  v.wtri = walls.triangle.data();
  v.wnormal = walls.normal.data();
  v.woverlap = walls.overlap.data();
  v.prims = st.primitives->data();
  v.prim_vel = st.primitive_velocity->data();
  v.meshes = st.meshes ? st.meshes->data() : nullptr;
  v.any_mesh = v.meshes != nullptr && !walls.mesh_index.empty();
  v.laws = st.laws;
  v.hdt = st.history_dt;
  v.dt = st.dt;
  v.single = st.single_spheres;
  v.any_range = st.laws->max_range() != 0.0;
  return v;
}

}  // namespace

namespace {

/// The first range that starts at or after `sphere`.
std::int64_t first_range_from(const std::int32_t* range_begin, std::int64_t ranges,
                              std::int64_t sphere) {
  return static_cast<std::int64_t>(std::lower_bound(range_begin, range_begin + ranges, sphere) -
                                   range_begin);
}

/// Thread t's own ranges [first, second): those that start in its share of the n spheres
/// (share_begin), the share the one-sphere integration gives it.
std::pair<std::int64_t, std::int64_t> share_ranges(const std::int32_t* range_begin,
                                                   std::int64_t ranges, std::int64_t n,
                                                   std::int64_t t, std::int64_t team) {
  return {
      first_range_from(range_begin, ranges, share_begin(n, t, team)),
      t + 1 == team ? ranges : first_range_from(range_begin, ranges, share_begin(n, t + 1, team))};
}

}  // namespace

void RangeClaims::reset(const std::int32_t* range_begin, std::int64_t ranges, std::int64_t n,
                        int team) {
  if (team > capacity_) {
    slots_ = std::make_unique<Slot[]>(2 * static_cast<std::size_t>(team));
    capacity_ = team;
  }
  team_ = team;
  for (int t = 0; t < team; ++t) {
    const auto [r0, r1] = share_ranges(range_begin, ranges, n, t, team);
    for (int phase = 0; phase < 2; ++phase) {  // range r = 2 i + phase
      const auto front = static_cast<std::uint64_t>((r0 - phase + 1) / 2);
      const auto back = static_cast<std::uint64_t>((r1 - phase + 1) / 2);
      slots_[(static_cast<std::size_t>(phase) * static_cast<std::size_t>(team)) +
             static_cast<std::size_t>(t)]
          .span.store(front << 32 | std::max(front, back), std::memory_order_relaxed);
    }
  }
}

bool RangeClaims::take(Slot& slot, bool front, std::int64_t& index) {
  std::uint64_t span = slot.span.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t f = span >> 32, b = span & 0xffffffffU;
    if (f >= b) {
      return false;
    }
    const std::uint64_t rest = front ? (f + 1) << 32 | b : f << 32 | (b - 1);
    if (slot.span.compare_exchange_weak(span, rest, std::memory_order_relaxed)) {
      index = static_cast<std::int64_t>(front ? f : b - 1);
      return true;
    }
  }
}

std::int64_t RangeClaims::next(int phase, int t) {
  Slot* const row = &slots_[static_cast<std::size_t>(phase) * static_cast<std::size_t>(team_)];
  std::int64_t i = 0;
  bool got = take(row[t], true, i);
  // Then the nearest shares first: the lower one's back and the higher one's front border t's.
  for (int d = 1; !got && d < team_; ++d) {
    got =
        (t - d >= 0 && take(row[t - d], false, i)) || (t + d < team_ && take(row[t + d], true, i));
  }
  return got ? 2 * i + phase : -1;
}

void prepare_contacts(const ForceStage& st) {
  // Before the team's region: every thread's views_of takes this array's data, and a resize in
  // the region by two threads at once (the first evaluation, when it was still empty) left one
  // thread's moments in a freed buffer, so 1 and 2 threads differed with rolling_limiter: body.
  if (st.body_rolling_limit) {
    st.spheres->rolling_moment.resize(st.spheres->size());
  }
  std::vector<ContactBatch>& scratch = *st.scratch;
  const int threads = omp_get_max_threads();
  if (scratch.size() < 2 * static_cast<std::size_t>(threads)) {
    scratch.resize(2 * static_cast<std::size_t>(threads));
  }
  if (st.claims != nullptr && threads > 1) {
    const SpherePairs& pairs = *st.pairs;
    st.claims->reset(pairs.range_begin.data(),
                     static_cast<std::int64_t>(pairs.range_begin.size()) - 1,
                     static_cast<std::int64_t>(st.spheres->size()), threads);
  }
}

void contacts_in_team(const ForceStage& st, std::int64_t t, std::int64_t team, double& max_fn) {
  const ContactViews v = views_of(st);
  std::vector<ContactBatch>& scratch = *st.scratch;
  const std::int64_t n = v.n, ranges = v.ranges;
  // Even ranges, then odd ones: range r writes only ranges r and r + 1, so the ranges of one
  // phase are independent, and each sphere's loads come in the same order on any thread count.
  // A thread takes the ranges that start in its share of the spheres (share_begin), the share the
  // one-sphere integration gives it: the spheres' lines then stay in its core's cache (with
  // ranges handed out dynamically, half of them moved between the cores twice a step, and two
  // threads ran the integration slower than one); only when its share is done does it take the
  // others' nearest ranges (RangeClaims).
  const bool claimed = team > 1 && st.claims != nullptr && st.claims->team() == team;
  const auto [r0, r1] = share_ranges(v.range_begin, ranges, n, t, team);
  for (int phase = 0; phase < 2; ++phase) {
    if (claimed) {
      for (std::int64_t r = st.claims->next(phase, static_cast<int>(t)); r >= 0;
           r = st.claims->next(phase, static_cast<int>(t))) {
        run_range(v, scratch, r, max_fn);
      }
    } else {
      for (std::int64_t r = r0 + ((r0 % 2) != phase ? 1 : 0); r < r1; r += 2) {
        run_range(v, scratch, r, max_fn);
      }
    }
    // After the odd phase the region's own join is the barrier (one wait less), unless a tail
    // runs in the region: it reads every sphere's loads.
    if (phase == 0 || (st.tail.run != nullptr && team > 1)) {
#pragma omp barrier
    }
  }
  if (st.tail.run != nullptr) {
    st.tail.run(st.tail.context, t, team);
  }
}

void evaluate_contacts(const ForceStage& st) {
  prepare_contacts(st);
  const auto n = static_cast<std::int64_t>(st.spheres->size());
  // The largest |F.n| of the sphere pairs: a maximum, the same for any order and thread count.
  double max_fn = 0.0;
#pragma omp parallel if (n >= st.parallel_min) reduction(max : max_fn)
  { contacts_in_team(st, omp_get_thread_num(), omp_get_num_threads(), max_fn); }
  st.pairs->max_normal_force = max_fn;
}

void reduce_to_bodies(SphereStore& spheres, BodyStore& bodies, bool single_spheres,
                      std::int64_t parallel_min) {
  const auto n = static_cast<std::int64_t>(bodies.size());
  if (single_spheres && spheres.force.size() == bodies.force.size()) {
    // The same values, without a pass over memory: the spheres' arrays are rewritten whole by
    // the next force stage before anything reads them.
    bodies.force.swap(spheres.force);
    bodies.torque.swap(spheres.torque);
    return;
  }
#pragma omp parallel if (n >= parallel_min)
  {
    const auto team = static_cast<std::int64_t>(omp_get_num_threads());
    const auto t = static_cast<std::int64_t>(omp_get_thread_num());
    reduce_body_range(spheres, bodies, share_begin(n, t, team), share_begin(n, t + 1, team));
  }
}

void reduce_body_range(const SphereStore& spheres, BodyStore& bodies, std::int64_t b0,
                       std::int64_t b1) {
  for (std::int64_t b = b0; b < b1; ++b) {
    Vec3 f, t;
    for (std::int32_t s = bodies.sphere_begin[b]; s < bodies.sphere_begin[b + 1]; ++s) {
      f += spheres.force[s];
      t += spheres.torque[s] + cross(spheres.offset[s], spheres.force[s]);
    }
    bodies.force[b] = f;
    bodies.torque[b] = t;
  }
}

}  // namespace clod
