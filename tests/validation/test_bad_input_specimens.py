#!/usr/bin/env python3
"""Bad specimen and geometry-window input (issue 6, the straw tube; docs/scenario.md `specimens`,
cylinder `side`, `active_from` / `active_until`): exit 2 with one line naming file, line and key,
and no results folder.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
b = ct.BadInput(t, "bad_input_specimens.yaml")
S = "specimens.0."
TUBE = "tube: {outer_diameter: 0.060, inner_diameter: 0.040, length: 0.010}"


def tube(name, new, key, says):
    line = "tube: {%s}" % new
    b.expect_error(name, b.variant(name, TUBE, line), S + "tube." + key, line, says)


tube("inner_not_less", "outer_diameter: 0.060, inner_diameter: 0.060, length: 0.010", "inner_diameter",
     ["must be less than outer_diameter"])
tube("wall_too_thin", "outer_diameter: 0.060, inner_diameter: 0.059, length: 0.010", "inner_diameter",
     ["thinner than one particle"])
tube("length_zero", "outer_diameter: 0.060, inner_diameter: 0.040, length: 0", "length", ["must be > 0"])
b.expect_error("two_sphere_template", b.variant("two_sphere_template", "template: straw\n", "template: duo\n"),
               S + "template", "template: duo", ["one-sphere particles"])
b.expect_error("no_self_bond", b.variant("no_self_bond", "template: straw\n", "template: steelball\n"),
               S + "template", "template: steelball", ["has no bond with itself"])
b.expect_error("press_too_slow", b.variant("press_too_slow", "press_speed: 0.25", "press_speed: 0.01"),
               S + "press_speed", "press_speed: 0.01", ["after the bonds form", "raise press_speed"])
b.expect_error("press_speed_zero", b.variant("press_speed_zero", "press_speed: 0.25", "press_speed: 0"),
               S + "press_speed", "press_speed: 0", ["must be > 0"])
b.expect_error("release_before_bonds",
               b.variant("release_before_bonds", "press_speed: 0.25", "press_speed: 0.25\n    release_at: 0.4"),
               S + "release_at", "release_at: 0.4", ["before the bonds form"])
b.expect_error("packing_too_high", b.variant("packing_too_high", "packing: 0.58", "packing: 0.8"),
               S + "packing", "packing: 0.8", ["(0, 0.74]"])
b.expect_error("unknown_key", b.variant("unknown_key", "packing: 0.58", "packnig: 0.58"),
               S + "packnig", "packnig: 0.58", ["did you mean 'packing'"])
b.expect_error("unknown_material", b.variant("unknown_material", "material: steel\n", "material: steal\n"),
               S + "material", "material: steal", ["did you mean 'steel'"])
b.expect_error("no_gravity", b.variant("no_gravity", "gravity: [0, 0, -9.81]", "gravity: [0, 0, 0]"),
               "specimens.0", "- name: tube", ["against gravity"])
b.expect_error("name_clash", b.variant("name_clash", "  lid: {plane:", "  tube_core: {plane:"),
               "specimens.0", "- name: tube", ["'tube_core' is already defined"])
# Geometry keys that the tube uses.
b.expect_error("side_bad", b.variant("side_bad", "length: 0.1}", "length: 0.1, side: outward}"),
               "geometries.pipe.cylinder.side", "side: outward", ["expected inside or outside"])
b.expect_error("side_mesh", b.variant("side_mesh", "length: 0.1}, material: steel}",
                                      "length: 0.1, side: outside}, as_mesh: true, material: steel}"),
               "geometries.pipe.cylinder.side", "side: outside", ["a mesh is two-sided"])
b.expect_error("until_before_from", b.variant("until_before_from", "normal: [0, 0, -1]}, material: steel}",
                                              "normal: [0, 0, -1]}, material: steel, active_from: 0.2, active_until: 0.1}"),
               "geometries.lid.active_until", "active_until: 0.1", ["greater than active_from"])
b.expect_error("from_negative", b.variant("from_negative", "normal: [0, 0, -1]}, material: steel}",
                                          "normal: [0, 0, -1]}, material: steel, active_from: -1}"),
               "geometries.lid.active_from", "active_from: -1", ["must be >= 0"])
rod_region = b.variant("rod_region", "length: 0.1}, material: steel}",
                       "length: 0.1, side: outside}, material: steel}\nfactories:\n  - {region: pipe, templates: {straw: 1}, count: 10}")
b.expect_error("rod_region", rod_region, "factories.0.region", "region: pipe", ["cannot be a factory region"])
t.finish()
