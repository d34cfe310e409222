#pragma once
// A small scenario for the output tests, written as YAML: four balls whose ids are not in the
// order that the neighbour list's locality sort gives them, over a floor, inside a box.
#include <string>

#include "io/scenario_yaml.hpp"

namespace clod::test {

inline Scenario four_balls() {
  const char* text = R"(simulation: {duration: 0.01, gravity: [0, 0, -9.81]}
materials: {glass: {density: 2500, poisson: 0.3, youngs_modulus: 1.0e7}}
interactions: [{pair: [glass, glass], restitution: 0.5, friction: 0.3, rolling_friction: 0.05}]
templates:
  ball: {material: glass, spheres: [{radius: 0.01}]}
  small: {material: glass, spheres: [{radius: 0.005}]}
particles:
  - {template: ball, position: [0.75, 0.02, 0.0101], velocity: [0.1, 0, 0], angular_velocity: [0, 3, 0], id: 10}
  - {template: ball, position: [0.05, 0.02, 0.0099], id: 30}
  - {template: small, position: [0.5, 0.02, 0.02], velocity: [0, 0, -0.3], id: 20}
  - {template: ball, position: [0.25, 0.02, 0.05]}
geometries:
  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: glass}
  bin: {box: {min: [-0.1, -0.1, -0.1], max: [1, 0.1, 0.2], open_top: true}, material: glass}
  drum: {cylinder: {center: [0.5, 0, 0], axis: [1, 0, 0], radius: 0.5, length: 2}, material: glass}
  lid: {plane: {point: [0, 0, 0.1], normal: [0, 0, -1]}, virtual: true}
output: {timeseries_every: 1.0e-3, vtk_every: 1.0e-3}
)";
  return load_scenario_text(text, "four_balls.yaml").scenario;
}

}  // namespace clod::test
