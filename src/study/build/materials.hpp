#pragma once
// The study's material values, written once: the 45 steel of the bin, the plate and the opener,
// the study soil and the straw (STUDY.md sections 3 and 4), and their interaction coefficients.
// Every scenario the study builds, in YAML (soil.cpp, straw_experiments.cpp) or in C++ (demo.cpp),
// takes them from here.
namespace clod::study {

struct MaterialValues {
  const char* name;
  double density;        ///< kg/m^3
  double poisson;        ///< -
  double shear_modulus;  ///< Pa
  /// E = 2 G (1 + nu), Pa.
  constexpr double young_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson); }
};

struct InteractionValues {
  double restitution;
  double friction;
  double rolling_friction;
};

inline constexpr MaterialValues kSteel{"steel", 7850.0, 0.3, 7.9e10};
inline constexpr MaterialValues kStudySoil{"soil", 1300.0, 0.37, 1.0e8};
inline constexpr MaterialValues kStraw{"straw", 470.0, 0.4, 1.7e6};

inline constexpr InteractionValues kSoilSoil{0.336, 0.212, 0.417};
inline constexpr InteractionValues kSoilSteel{0.112, 0.252, 0.157};
/// Straw-straw coefficients are not given: the straw-steel values (STUDY.md section 4).
inline constexpr InteractionValues kStrawSteel{0.663, 0.226, 0.119};
inline constexpr InteractionValues kStrawStraw = kStrawSteel;

}  // namespace clod::study
