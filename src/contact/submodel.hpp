#pragma once
// What every contact sub-model declares once, in its own header (as LAMMPS GRANULAR splits a pair
// law into normal, damping, tangential and rolling sub-models): its parameter struct (`Params`),
// the members of ContactHistoryRow it owns and their width, and the groups of ContactBatch columns
// its rows need. A PairLaw ORs the declarations of the sub-models it is made of once, at set-up
// (PairTable::build); the force stage reads the result as plain bits (no virtual call, no string,
// nothing allocated per contact).
namespace clod {

/// The members of ContactHistoryRow (state/contact_store.hpp), one bit each.
enum HistoryMember : unsigned {
  kHistoryTangential = 1u << 0,  ///< ContactHistoryRow::tangential, 3 doubles
  kHistoryRolling = 1u << 1,     ///< ContactHistoryRow::rolling, 3 doubles
  kHistoryMaxOverlap = 1u << 2,  ///< ContactHistoryRow::max_overlap, 1 double
};

/// Groups of ContactBatch columns (engine/contact_batch.hpp) beyond the plain Hertz-Mindlin ones
/// every row fills; a batch fills and reads a group only when one of its rows needs it.
enum BatchColumns : unsigned {
  kColumnsLimiter = 1u << 0,    ///< kLimitI, kLimitJ: the rolling limiter's caps
  kColumnsBodyLimit = 1u << 1,  ///< kRollMi, kRollMj summed per body
  kColumnsExtended = 1u << 2,   ///< the extended arithmetic: kCbrtR .. kJkrPull, kActive out
  kColumnsJkr = 1u << 3,        ///< kCbrtR and the JKR solve
  kColumnsRollingC = 1u << 4,   ///< kMkx.., kInvIi, kInvIj: the type C spring
  kColumnsEepa = 1u << 5,       ///< kEepaMax .. kEepaTan
  kColumnsRollingA = 1u << 6,   ///< kSix .. kSjz (the spin directions) and the type A moments
};

/// One sub-model's declaration, or the union of a pair law's sub-models.
struct SubmodelTraits {
  unsigned history = 0;   ///< HistoryMember bits it owns
  int history_width = 0;  ///< doubles of history it carries per contact
  unsigned columns = 0;   ///< BatchColumns bits its rows need

  constexpr bool owns(HistoryMember m) const { return (history & m) != 0; }
  constexpr bool needs(BatchColumns c) const { return (columns & c) != 0; }
};

/// The union of two declarations (no history member is owned twice).
constexpr SubmodelTraits operator|(SubmodelTraits a, SubmodelTraits b) {
  return {a.history | b.history, a.history_width + b.history_width, a.columns | b.columns};
}

/// `t` when `on`, else no declaration: the sub-models a pair law leaves out.
constexpr SubmodelTraits when(bool on, SubmodelTraits t) { return on ? t : SubmodelTraits{}; }

}  // namespace clod
