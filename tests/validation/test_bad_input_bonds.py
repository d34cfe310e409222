#!/usr/bin/env python3
"""Bad bond input (issue: bonded corn straw): stiffness or strength <= 0, bond radius <= 0, both
radius and radius_scale, a bond in a row whose material is not in the table, an unknown bond key:
exit 2 with one line naming file, line and key. `form_at` after the end of the run is a warning.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import clodtest as ct

t = ct.Test(__doc__)
b = ct.BadInput(t, "bad_input_bonds.yaml")
K = "interactions.0.bond."
for key, good in (("normal_stiffness", "9.361e7"), ("shear_stiffness", "9.845e7"),
                  ("critical_normal_stress", "1.0e8"), ("critical_shear_stress", "1.0e8")):
    for bad in ("0", "-1.0e7"):
        name = "%s_%s" % (key, bad)
        b.expect_error(name, b.variant(name, "%s: %s" % (key, good), "%s: %s" % (key, bad)), K + key,
                       "%s: %s" % (key, bad), ["must be > 0"])
b.expect_error("radius_scale_0", b.variant("radius_scale_0", "radius_scale: 1.0", "radius_scale: 0"),
               K + "radius_scale", "radius_scale: 0", ["must be > 0"])
b.expect_error("radius_negative", b.variant("radius_negative", "radius_scale: 1.0", "radius: -1.0e-3"),
               K + "radius", "radius: -1.0e-3", ["must be > 0"])
both = b.variant("radius_both", "radius_scale: 1.0", "radius_scale: 1.0\n      radius: 1.0e-3")
b.expect_error("radius_both", both, K + "radius_scale", "radius_scale: 1.0", ["either radius"])
b.expect_error("contact_radius_0", b.variant("contact_radius_0", "contact_radius: 1.05e-3", "contact_radius: 0"),
               K + "contact_radius", "contact_radius: 0", ["must be > 0"])
b.expect_error("unknown_bond_key", b.variant("unknown_bond_key", "form_at: 0.0", "form_att: 0.0"),
               K + "form_att", "form_att: 0.0", ["did you mean 'form_at'"])
b.expect_error("bond_pair_unknown_material", b.variant("bond_pair_unknown_material", "pair: [straw, straw]",
                                                        "pair: [straw, stalk]"),
               "interactions.0.pair.1", "pair: [straw, stalk]", ["unknown material 'stalk'"])
b.expect_warning("form_after_end", b.variant("form_after_end", "form_at: 0.0", "form_at: 2.0"),
                 r"warning: .*form_after_end\.yaml:%d: interactions\.0\.bond\.form_at: .*after the end"
                 % b.line_of(t.path("form_after_end.yaml"), "form_at: 2.0"))
t.finish()
