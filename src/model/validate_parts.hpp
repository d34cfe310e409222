#pragma once
// The sections of model/validate.cpp, one file per family of keys (validate_interactions.cpp,
// validate_bodies.cpp: geometries and factories); each appends its problems by key path.
#include <cmath>
#include <string>
#include <vector>

#include "model/validate.hpp"

namespace clod::checks {

/// > 0 and finite (NaN fails every comparison, so it is caught too).
inline bool positive(double x) { return x > 0.0 && std::isfinite(x); }
/// >= 0 and finite.
inline bool non_negative(double x) { return x >= 0.0 && std::isfinite(x); }

void interactions(const Scenario& sc, std::vector<Problem>& out);
void geometries(const Scenario& sc, std::vector<Problem>& out);
void factories(const Scenario& sc, std::vector<Problem>& out);

}  // namespace clod::checks
