#pragma once
// The soil of the lab experiments (compress; lab_experiments.cpp): the study's soil model
// (soil.hpp) with, optionally, the EEPA contact for soil-soil (docs/contact-models.md), its pour
// and the measure of a bed in a cylinder.
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "study/build/params.hpp"

namespace clod {
class Simulation;
}

namespace clod::study {

/// The soil model's keys (calibration_model_keys), the clumps' mix and sizes, and the soil-soil
/// contact's (soil_contact_keys: `soil_model` jkr, the paper's, or eepa, with its constants).
std::vector<ParamDef> lab_soil_keys();
/// The model (simulation without duration, materials, interactions, templates).
YAML::Node lab_soil_model(const Params& p, std::uint64_t seed, double max_speed);
/// A static factory of `mass` kg of the clumps in `region`.
YAML::Node lab_soil_factory(const Params& p, const std::string& region, double mass);
/// The bodies and contacts of a prepared bed (the checkpoint of its last step) as the
/// scenario's particles.
void add_lab_bed(YAML::Node& root, const std::string& bed_checkpoint);
/// The largest extent of one particle (m).
double lab_particle_size(const Params& p);
/// The keys that go together; throws InputError naming the key.
void check_lab_soil(const Params& p);
/// A bed around the vertical axis through `centre` (x, y): its height (the median over columns of
/// 10 mm within 0.8 `radius` of the axis of the top of the highest sphere), mass, bulk density
/// (mass over `area` x height), the highest sphere top anywhere, particles, kinetic energy.
nlohmann::ordered_json measure_lab_bed(const Simulation& sim, double radius,
                                       std::pair<double, double> centre, double area);

}  // namespace clod::study
