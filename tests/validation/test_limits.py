#!/usr/bin/env python3
"""Limits and magnitudes (docs/scenario.md "Limits"): numbers valid one by one but absurd together
are refused before anything is written (exit 2, one line naming file, line and key), instead of
running out of memory or on to a "finished" status with garbage.

- a factory of 1e12 particles: refused with its memory estimate against this machine's memory;
- a factory with a total mass that needs 1e12 of its lightest body: the same;
- a duration that is 1e15 steps; a timeseries interval that writes 1e9 rows; a VTK interval that
  writes 1e7 frames;
- a template so small that its mass is zero (radius 1e-200 m: r^3 underflows), and a density so
  large that its mass is not finite (1e308 kg/m^3 times a sphere of radius 10 m).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
B = ct.BadInput(t, "bad_input_base.yaml")
variant, expect_error = B.variant, B.expect_error

FACTORY = ("output: {timeseries_every: 1.0e-4}",
           "geometries:\n  box: {box: {min: [0, 0, 0], max: [1, 1, 1]}, virtual: true}\n"
           "factories:\n  - {name: pour, region: box, templates: {ball: 1.0}, %s}\n"
           "output: {timeseries_every: 1.0e-4}")
base = B.base.replace("geometries:\n  floor: {plane: {point: [0, 0, 0], normal: [0, 0, 1]}, material: glass}\n", "")
B.base = base

huge = variant("huge_count", FACTORY[0], FACTORY[1] % "count: 1000000000000")
expect_error("huge_count", huge, "factories.0.count", "count: 1000000000000", ["GB of memory", "this machine has"])
heavy = variant("huge_mass", FACTORY[0], FACTORY[1] % "total_mass: 5.0e9")
expect_error("huge_mass", heavy, "factories.0.total_mass", "total_mass: 5.0e9", ["GB of memory"])

expect_error("steps", variant("steps", "duration: 1.0e-3", "duration: 1.0e10"),
             "simulation.duration", "duration: 1.0e10", ["steps, more than"])
expect_error("rows", variant("rows", "output: {timeseries_every: 1.0e-4}", "output: {timeseries_every: 1.0e-12}"),
             "output.timeseries_every", "timeseries_every", ["rows over the run"],
             sets=["simulation.duration=1.0e4"])
expect_error("frames", variant("frames", "output: {timeseries_every: 1.0e-4}",
                               "output: {timeseries_every: 1.0e-4, vtk_every: 1.0e-5}"),
             "output.vtk_every", "vtk_every", ["VTK frames over the run"], sets=["simulation.duration=200"])
expect_error("tiny", variant("tiny", "radius: 0.01", "radius: 1.0e-200"),
             "templates.ball.spheres", "spheres:", ["not positive finite"])
dense = variant("dense", "density: 2500", "density: 1.0e308")
ct.write_text(dense, ct.read_text(dense).replace("radius: 0.01", "radius: 10"))
expect_error("dense", dense, "templates.ball.spheres", "spheres:", ["not positive finite"])

t.finish()
