#pragma once
// `clod export liggghts`: a scenario as a LIGGGHTS 3.8 input deck that runs the same case
// (docs/crosscheck.md has the mapping, key by key). Only the subset that maps exactly is written;
// anything else is refused with an InputError naming the key and why, before a file is written.
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

class Simulation;

/// One file of the deck: its path relative to the deck's folder and its content.
struct DeckFile {
  std::string path;
  std::string text;
};

struct LiggghtsDeck {
  std::vector<DeckFile> files;     ///< in.clod, data.clod, meshes/*.stl, README
  std::vector<std::string> notes;  ///< where LIGGGHTS' law differs in a documented detail
  std::string command;             ///< how to run it, from the deck's folder
};

/// Throws InputError (file, line, key, why) for the first key outside the exported subset.
void check_liggghts_subset(const Scenario& sc);

/// The deck of `sc`; `start` is a Simulation just set up from `sc`: the spheres it holds (read
/// from files and placed by static factories at t = 0) are the deck's starting state, and its
/// time step and skin are the deck's. Calls check_liggghts_subset first.
LiggghtsDeck liggghts_deck(const Scenario& sc, const Simulation& start);

/// Whether template `t` is a clump (more than one sphere).
bool is_clump_template(const Scenario& sc, int t);

/// Whether the deck makes factory `f`'s bodies itself: a factory of clumps, exported as
/// particletemplate/multisphere + particledistribution/discrete/numberbased + insert/pack
/// (a statistical match). Other (static) factories' spheres are in data.clod, clod's own start.
bool inserted_by_liggghts(const Scenario& sc, const FactorySpec& f);

/// The deck's lines for those factories (empty without one): a block region, the templates at
/// the factory's scale with clod's mass and principal inertia, the number fractions and
/// insert/pack, then fix multisphere. Throws InputError where the start state already holds
/// particles in a region (insert/pack would count them towards the region's number).
std::string insertion_section(const Scenario& sc, const Simulation& start);

/// Writes every file under `dir` (created with its subfolders); throws std::runtime_error when a
/// file cannot be written.
void write_deck(const LiggghtsDeck& deck, const std::string& dir);

}  // namespace clod
