#pragma once
// The force stage over a batch of contacts, struct of arrays: one loop reads each row's fields,
// calls the contact law (the branch-free functions of contact/hertz_mindlin.hpp, jkr.hpp and
// rolling.hpp, the same ones the scalar laws and their unit tests use) and writes the results, so
// that the compiler vectorises it (SSE2, and AVX2 through function multi-versioning where the CPU
// has it). IEEE add, multiply, divide and square root are correctly rounded in every ISA and the
// build does not contract to FMA, so every version gives the same bits.
#include <cstddef>
#include <cstdint>

#include "contact/pair_table.hpp"

namespace clod {

/// A fixed-capacity batch of sphere-sphere or sphere-wall contacts, one array per scalar. The
/// capacity is a compile-time constant so that every field is a constant offset from one base:
/// filling a row is one store per value. 256 B per field (the plain fields of the pair and the wall
/// batch, 12 KiB each, fit in L1 with the spheres they read); a batch without JKR or type C rows
/// touches only the fields before kCbrtR (the extended ones come last, so they cost it nothing).
struct ContactBatch {
  static constexpr std::size_t kCapacity = 32;
  enum Field : int {
    // pairs: dx = x_i - x_j in; the normal, overlap and levers are derived.
    // walls: the normal, overlap, levers, R* and m* are given directly.
    kDx,
    kDy,
    kDz,
    kRi,
    kRj,
    kInvMi,
    kInvMj,
    kNx,
    kNy,
    kNz,
    kOverlap,
    kLeverI,
    kLeverJ,
    kRollI,
    kRollJ,
    kREff,
    kMEff,
    kDvx,
    kDvy,
    kDvz,
    kWix,
    kWiy,
    kWiz,
    kWjx,
    kWjy,
    kWjz,
    kSix,
    kSiy,
    kSiz,
    kSjx,
    kSjy,
    kSjz,
    kLimitI,  ///< the rolling limiter's cap on body i (N m), filled only for limiter rows
    kLimitJ,  ///< the same on body j; fill_laws sets no cap on the other rows of a limiter batch
    kXix,
    kXiy,
    kXiz,  // tangential spring, in and out
    kFx,
    kFy,
    kFz,
    kTix,
    kTiy,
    kTiz,
    kTjx,
    kTjy,
    kTjz,
    kRollMi,  ///< out: |standard rolling torque| on body i (N m), in kTix..; 0 without one
    kRollMj,  ///< out: the same on body j
    // per-contact law (filled only when the batch mixes material pairs)
    kEStar,
    kGStar,
    kDamping,
    kTanRatio,
    kFriction,
    kClamp,
    kMuRoll,
    // Extended rows (JKR cohesion, type C rolling; read only when `extended` is set). The
    // geometry of every row in an extended batch:
    kCbrtR,   ///< R*^{1/3} (m^{1/3}) of JKR rows, for the cut-off and the Newton start
    kActive,  ///< out: 1 in contact, 0 beyond the JKR cut-off (then every output is zero)
    kMkx,
    kMky,
    kMkz,    ///< type C rolling spring M_k (N m), in and out
    kInvIi,  ///< 1/(kg m^2), body i (type C rows only)
    kInvIj,  ///< 1/(kg m^2), body j; 0 for a wall (type C rows only)
    // per-contact extended law (filled only when the batch mixes material pairs)
    kJkrC,      ///< JkrParams::c (0 = no cohesion)
    kJkrAtt,    ///< JkrParams::attraction
    kJkrCut,    ///< JkrParams::cutoff_factor
    kJkrStart,  ///< JkrParams::start_factor
    kMuRollC,   ///< mu_r of type C (0 = no type C)
    kRollDamp,  ///< eta of the type C dashpot
    // JKR scratch: the contact-radius solve runs as passes over the rows before the law
    kJkrX,     ///< x = sqrt(a), m^{1/2}
    kJkrD,     ///< the overlap solved for, max(delta, delta_c)
    kJkrInvR,  ///< 1/R*
    // ... and its result (jkr_contact), read by the law's pass
    kJkrRadius,        ///< a (m): x^2, or sqrt(R* delta) on rows without cohesion
    kJkrHertzOverlap,  ///< a^2/R* (m), delta on rows without cohesion
    kJkrPull,          ///< the attraction 4 sqrt(pi gamma E*) a^{3/2} (N), 0 without cohesion
    // EEPA rows (read only when `eepa` is set): the history in and out, and eepa_pass's results
    kEepaMax,    ///< the largest overlap delta_max (m), in and out; 0 on other rows
    kEepaForce,  ///< F_h (N): f0, the branches and the adhesion, without damping
    kEepaRep,    ///< the branches' repulsive part (N): caps friction and rolling
    kEepaOn,     ///< 1 on EEPA rows, 0 on the others
    kEepaTan,    ///< the tangential stiffness multiplier (1 on the other rows)
    // Clump pairs: each sphere's offset d from its body's centre of mass (batch_clump_levers)
    kDix,
    kDiy,
    kDiz,
    kDjx,
    kDjy,
    kDjz,
    kFieldCount
  };
  alignas(64) double f[kFieldCount][kCapacity];
  std::int32_t index[kCapacity];  ///< pair (or wall-pair) index of each row
  std::int32_t owner[kCapacity];  ///< sphere i of each row
  const PairLaw* law[kCapacity];  ///< the row's law
  std::size_t size = 0;
  bool mixed = false;       ///< rows have different laws (then the law fields are filled)
  bool limiter = false;     ///< some row uses the rolling limiter (then kLimitI/J are filled)
  bool extended = false;    ///< some row has JKR cohesion or type C rolling (PairLaw::extended)
  bool cohesive = false;    ///< some row has JKR cohesion (then kActive is written)
  bool epsd = false;        ///< some row has type C rolling (then kActive is written)
  bool eepa = false;        ///< some row has the EEPA normal model (then kActive is written)
  bool body_limit = false;  ///< some row's rolling is capped per body (kRollMi/J are summed)
  /// Some row has type A rolling with mu_r > 0: the spin directions kSix.. are filled and the
  /// moments computed. Without, a row's torque is the contact force's alone and kRollMi/J are 0:
  /// the loads the same bits, since a moment of 0 adds only a signed zero to a torque, and a sum
  /// that starts at +0 never becomes -0.
  bool rolling_a = false;
};

/// Pairs only: normal, overlap, levers r - delta/2 (also set as the rolling levers, right for
/// bodies of one sphere), R* and m* from dx, radii and inverse masses.
/// Copies each row's law parameters into the per-row fields, needed only when the rows' laws
/// differ (`mixed`; the JKR and type C fields also when `extended`); in a mixed batch with some
/// limiter rows, the other rows get no cap (kLimitI/J = inf: the force stage fills them only for
/// rows with the limiter).
void fill_laws(ContactBatch& b);
void batch_pair_geometry(ContactBatch& b);
/// The spin directions w/|w| (kSix.., kSjx..; zero where w = 0) from the angular velocities, to
/// the bit what spin_of gives.
void batch_spin_directions(ContactBatch& b);
/// Clump pairs: the rolling levers, the distances from each body's centre of mass to the contact
/// point, |d_i - l_i n| and |d_j + l_j n| (kRollI, kRollJ) from the offsets kDix.., kDjx...
void batch_clump_levers(ContactBatch& b);
/// Hertz-Mindlin with the tangential spring and standard rolling resistance (MODELS.md 1-2) on
/// every row; `history_dt` advances the springs (0 = set-up evaluation). A batch with `extended`
/// set also evaluates JKR cohesion (MODELS.md 3: the force on the contact radius, damping and
/// stiffness on it, friction capped by the repulsive part, nothing beyond the cut-off, kActive
/// out) and type C rolling (MODELS.md 2, spring kMk); a row without either gives the same bits
/// in both paths, so the batch's composition never changes a result. EEPA rows (`eepa`) take
/// their normal force from contact/eepa.hpp (kEepaMax in and out).
void batch_hertz_mindlin(ContactBatch& b, double history_dt);

}  // namespace clod
