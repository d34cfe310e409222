#pragma once
// Bodies from a CSV file with a header naming at least id,x,y,z (and optionally vx,vy,vz,wx,wy,wz;
// other columns are ignored), SI units.
#include <string>
#include <vector>

#include "model/scenario.hpp"

namespace clod {

/// Appends one ParticleSpec per row. `where` is the scenario key that named the file (for a missing
/// file); bad rows are reported with the CSV file and line. Optional columns `scale` and
/// `qw,qx,qy,qz` (all four) give the size factor and orientation (a final.csv reads back whole).
/// With `only_template` set, the file needs a `template` column and only rows naming it are read.
void read_particle_csv(const std::string& path, int template_index, const SourceLocation& where,
                       const std::string& key, std::vector<ParticleSpec>& out,
                       const std::string* only_template = nullptr);

}  // namespace clod
