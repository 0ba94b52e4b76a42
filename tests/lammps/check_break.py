"""Deck tests of pair_style gran/vepd through a bond's break (issue 17, in.vepd_break):
the broken contact's linear law starts at the bond's force of the breaking step
(docs/vepd-core.md, "Break: continuous transition to friction").  From the force on atom 1
printed every step: the normal force is continuous to 1 % from the last bonded step to the
first broken one (a bond pulled apart: the linear law starts at zero, it cannot pull), the
shear force continuous to 1 % or at the Coulomb limit mu |F_n| (to 1e-12)."""

import math
import os

import asphalt_io
import lmptest

MU = 0.5                    # AC10.vepd, linear mastic mastic (Table 1's aggregate-aggregate)


def forces(d, k, dim):
    """Normal force on atom 1 (> 0 compression: n is from atom 2 to atom 1, -x) and the
    magnitude of its shear force, at row k."""
    fs = math.hypot(d["fy1"][k], d["fz1"][k] if dim == 3 else 0.0)
    return -d["fx1"][k], fs


def the_break(c, d):
    """Index of the first broken row (the rows of each run's set-up repeat a step)."""
    for k in range(1, len(d["t"])):
        if d["intact"][k - 1] == 1 and d["intact"][k] == 0:
            return k
    c.true("the bond broke", False)
    c.finish()


def check_case(args, c, case, dim=2, variables=None):
    r = lmptest.Run(args, "in.vepd_break", variables=dict({"case": case, "dim": dim}, **(variables or {})))
    r.require_ok()
    d = r.table("break.dat")
    k = the_break(c, d)
    (fn0, fs0), (fn1, fs1) = forces(d, k - 1, dim), forces(d, k, dim)
    print(f"{case} {dim}D: break at t = {d['t'][k]:.7g} s: F_n {fn0:.10g} -> {fn1:.10g} N, "
          f"|F_s| {fs0:.10g} -> {fs1:.10g} N (mu |F_n| = {MU * abs(fn1):.10g} N)")
    if case == "t":
        c.true(f"the bond pulls at the break ({fn0:g} N)", fn0 < 0.0)
        c.true(f"still closer than the bonding distance (x2 = {d['x2'][k]:.6g} m)", d["x2"][k] < 2e-3 - 1e-6)
        # the linear law cannot pull: it starts at zero, not at k_n (r_ref - r)
        c.close("normal force after the break", fn1, 0.0, atol=0.0)
        c.close("shear force after the break", fs1, 0.0, atol=0.0)
    else:
        c.true(f"the bond is compressive at the break ({fn0:g} N)", fn0 > 0.0)
        c.close("normal force continuous at the break", fn1, fn0, rtol=0.01)
        coulomb = MU * abs(fn1)
        c.true(f"shear force continuous at the break or at mu |F_n|: {fs0:.10g} -> {fs1:.10g} "
               f"(mu |F_n| = {coulomb:.10g})",
               abs(fs1 - fs0) <= 0.01 * fs0 or abs(fs1 - coulomb) <= 1e-12 * coulomb)
        c.true("shear force within the Coulomb limit", fs1 <= coulomb * (1 + 1e-12))
        # compute vepd/local reads the broken contact (its r0) as the pair applies it
        rows = asphalt_io.last_frame(r.path("local.dump"), arrays=False).rows
        c.true("vepd/local: one linear-law contact of atoms 1 and 2",
               len(rows) == 1 and sorted(rows[0][:2]) == [1, 2] and rows[0][3] == 0)
        if rows:
            c.close("vepd/local: the normal force of the last step", rows[0][4], -d["fx1"][-1], rtol=1e-12)
    r.cleanup()


CASES = {
    "tension": lambda a, c: check_case(a, c, "t", variables={
        "rate": 0.05, "steps": 900, "pfile": os.path.join(lmptest.HERE, "param_files", "fast_ve_damage.vepd")}),
    "compression_shear": lambda a, c: check_case(a, c, "c", variables={"steps": 200000}),
    "compression_shear_3d": lambda a, c: check_case(a, c, "c", dim=3, variables={"steps": 200000}),
    "shear": lambda a, c: check_case(a, c, "s", variables={"steps": 200000}),
}

if __name__ == "__main__":
    args = lmptest.parser(CASES).parse_args()
    c = lmptest.Checker(f"vepd.break_{args.case}")
    CASES[args.case](args, c)
    c.finish()
