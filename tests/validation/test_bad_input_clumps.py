#!/usr/bin/env python3
"""Bad input for clumps and factories (issue: "clear errors naming the key"): a template with no
spheres, a sphere of radius <= 0, number fractions that do not sum to 1, min > max, a region that
cannot hold one particle, and a few more. Each: exit 2, one stderr line 'clod: error: FILE:LINE:
KEY: ...', no results folder.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
B = ct.BadInput(t, "factory_bin.yaml")
BASE = B.base
variant, expect_error = B.variant, B.expect_error


two_spheres = """    spheres:
      - {center: [ 0.0005, 0, 0], radius: 0.002}
      - {center: [-0.0005, 0, 0], radius: 0.002}"""
expect_error("no_spheres", variant("no_spheres", two_spheres, "    spheres: []"),
             "templates.long2.spheres", "spheres: []", ["at least one sphere"])
expect_error("zero_radius", variant("zero_radius", "{center: [-0.0005, 0, 0], radius: 0.002}",
                                    "{center: [-0.0005, 0, 0], radius: 0.0}"),
             "templates.long2.spheres.1.radius", "radius: 0.0}", ["must be > 0"])
expect_error("negative_radius", variant("negative_radius", "{center: [-0.00071,  0.00041, 0], radius: 0.002}",
                                        "{center: [-0.00071,  0.00041, 0], radius: -0.002}"),
             "templates.triple3.spheres.1.radius", "radius: -0.002", ["must be > 0"])
expect_error("fractions", variant("fractions", "{long2: 0.5, triple3: 0.5}", "{long2: 0.5, triple3: 0.6}"),
             "factories.0.templates", "triple3: 0.6", ["sum to 1.1, not 1"])
expect_error("min_above_max", variant("min_above_max", "min: 0.827, max: 1.25", "min: 1.3, max: 1.25"),
             "factories.0.size.min", "min: 1.3", ["greater than max"])
expect_error("uniform_min_above_max", variant("uniform_min_above_max",
                                              "{distribution: normal, mean: 0.98, std: 0.379, min: 0.827, max: 1.25}",
                                              "{distribution: uniform, min: 2, max: 1}"),
             "factories.0.size.min", "min: 2, max: 1", ["greater than max"])
expect_error("region_too_small", ct.write_text(t.path("region_too_small.yaml"), BASE.replace(
        "region: tall", "region: tiny", 1).replace(
        "  corner:", "  tiny: {box: {min: [0, 0, 0], max: [0.004, 0.004, 0.004]}, virtual: true}\n  corner:", 1)),
    "factories.0.region", "region: tiny", ["cannot hold one particle", "'tiny'"])
expect_error("region_plane", ct.write_text(t.path("region_plane.yaml"), BASE.replace(
    "region: tall", "region: sky", 1).replace(
    "  corner:", "  sky: {plane: {point: [0, 0, 0.2], normal: [0, 0, -1]}, virtual: true}\n  corner:", 1)),
    "factories.0.region", "region: sky", ["box, a cylinder or a rectangle"])
expect_error("unknown_template", variant("unknown_template", "{long2: 0.5, triple3: 0.5}", "{long2: 0.5, tripel3: 0.5}"),
             "factories.0.templates.tripel3", "tripel3", ["unknown template", "did you mean 'triple3'"])
expect_error("unknown_distribution", variant("unknown_distribution", "distribution: normal", "distribution: gauss"),
             "factories.0.size.distribution", "gauss", ["unknown distribution"])
expect_error("unknown_region", variant("unknown_region", "region: tall", "region: tal"),
             "factories.0.region", "region: tal", ["unknown geometry", "did you mean 'tall'"])
expect_error("no_limit", variant("no_limit", "    total_mass: 0.55\n", ""),
             "factories.0", "- name: fill", ["total_mass", "count"])
t.finish()
