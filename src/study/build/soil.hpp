#pragma once
// The study's soil (STUDY.md section 3) and its bin (section 5, "Soil bin preparation"), as
// scenario trees: the model block shared by the bed and the cuts, the bed's scenario, and the
// measurements of a prepared bed.
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>

#include "study/build/params.hpp"

namespace clod {
class Simulation;
}

namespace clod::study {

/// The keys of the soil model and the bin (every soil experiment has them).
/// The study's clump shapes and sizes (the 2- and 3-sphere clumps, their size factor): the soil
/// bin's keys and the lab tests' (lab_soil_keys) share them.
std::vector<ParamDef> soil_clump_keys();
std::vector<ParamDef> soil_bin_keys();
/// The soil-soil contact's keys, shared by every soil experiment (the bin's and the lab tests'):
/// `soil_model` (jkr: the paper's Hertz-Mindlin with JKR; eepa: the elasto-plastic EEPA) and the
/// EEPA constants (plasticity ratio, pull-off force, surface energy, slope exponent).
std::vector<ParamDef> soil_contact_keys();
/// Whether the keys ask for the EEPA soil (`soil_model: eepa`).
bool eepa_soil(const Params& p);
/// The soil-soil interaction (interactions[0] of soil_model) as the keys' soil model: unchanged
/// for jkr, EEPA in place of JKR for eepa (soil-steel stays Hertz-Mindlin).
void apply_soil_contact(YAML::Node& root, const Params& p);

/// simulation (without duration), materials, interactions and templates of the soil runs.
YAML::Node soil_model(const Params& p, std::uint64_t seed);

/// The `rolling_limiter` key's value (0, 1 or 2) as the scenario's word for it; another value
/// is an error naming the key.
int rolling_limiter_key(const Params& p);

/// The values the soil model takes from an experiment's keys.
struct SoilModelValues {
  double surface_energy = 0.74;  ///< J/m^2, soil-soil JKR
  /// 0 none, 1 each contact's torque capped at I|w|/dt, 2 a body's sum capped (docs/scenario.md)
  int rolling_limiter = 1;
  double rayleigh_fraction = 0.2;
  double max_speed = 3.0;  ///< m/s, for the Hertz contact-time check
};
/// The same model for an experiment that has no bin keys (the calibration experiments):
/// materials soil and steel, interactions soil-soil (0) and soil-steel (1), templates long2 and
/// triple3.
YAML::Node soil_model(const SoilModelValues& v, std::uint64_t seed);

/// The bin's floor and four walls (planes bin_floor, bin_x0, bin_x1, bin_y0, bin_y1).
void add_bin(YAML::Node& root, const Params& p);
/// The prepared bed's bodies and contacts (the checkpoint of its last step, final_checkpoint())
/// as the scenario's particles.
void add_bed(YAML::Node& root, const std::string& bed_checkpoint);

/// The bed: pour, compact, hold, lift the plate, settle (docs/experiments.md "soil-bin").
YAML::Node soil_bin_scenario(const Params& p, std::uint64_t seed);

/// kg/m^3: the density at which the soil fills the bin below the plate's lowest height
/// (press_bulk_density, else target_bulk_density).
double press_bulk_density(const Params& p);
/// The plate's lowest height (m above the floor): `plate_height`, or the height at which the
/// poured mass fills the bin at press_bulk_density().
double plate_height(const Params& p);
/// The bed's height expected at rest, for the checks before anything runs (m): where the poured
/// mass fills the bin at target_bulk_density (the plate's lowest height if `plate_height` is
/// given).
double nominal_bed_height(const Params& p);

/// The largest extent of one soil particle (m): the 2-sphere clump at the largest scale.
double particle_size(const Params& p);

/// The defaults that follow another key: the EEPA soil's target is the paper's 1028 kg/m^3 (a
/// value given with --set wins). Every experiment on the bin calls it before check_soil_bin.
void soil_bin_defaults(Params& p);
/// The defaults that follow `soil_model` in every soil experiment (the lab tests' too): the EEPA
/// soil's shorter time step (`rayleigh_fraction` kEepaRayleighFraction unless given).
void soil_model_defaults(Params& p);
/// The EEPA soil's time step at plasticity ratio 0.8, as a fraction of the Rayleigh step
/// (soil_model_defaults scales it with sqrt(1 - ratio)).
constexpr double kEepaRayleighFraction = 0.05;
/// Checks the keys that go together (pour over before the plate comes, the plate above the floor,
/// ...); throws InputError naming the key.
void check_soil_bin(const Params& p);

/// The prepared bed's figures: bed height (median of the column tops), bulk density, count and
/// mass, kinetic energy, floor and bin load against the weight.
nlohmann::ordered_json measure_bed(const Simulation& sim, const Params& p);

}  // namespace clod::study
