"""granudrag_tools.validation.tables: the markdown tables of docs/validation/VALIDATION.md and
docs/yield/YIELD.md from their CSV files, so the reports' numbers are the files' numbers.

    python/run validation.tables docs/validation [--fill VALIDATION.md]
    python/run validation.tables docs/yield [--fill YIELD.md]
    python/run validation.tables docs/validation --fill docs/validation/READINGS.md

Prints each table; with --fill, replaces the report's table blocks (the lines between
`<!-- table NAME -->` and `<!-- end -->`) with them.
"""
import argparse
import functools
import math
import os
import re

from .. import files as gf, physics, sweeps
from ..files import rows
from ..physics import model_of, moving


def g(x, digits=4):
    return f"{float(x):.{digits}g}"


def markdown(header, cells):
    """A markdown table: the header's columns, a rule, one line per row of cells."""
    line = lambda c: "| " + " | ".join(c) + " |"  # noqa: E731
    return [line(header), line(["---"] * len(header))] + [line(c) for c in cells]


def pm(value, err, digits=5):
    return f"{float(value):.{digits}f} +- {float(err):.{digits}f}"


def protocol(d):
    return markdown(["F_ex", "V plain drive", "V counterforce", "difference", "V_lab plain / counterforce"],
                    [[g(r["F_ex"]), pm(r["V_plain"], r["V_plain_err"]), pm(r["V_counter"], r["V_counter_err"]),
                      f"{float(r['difference_sigmas']):+.2f} errors",
                      f"{float(r['V_lab_plain']):.5f} / {float(r['V_lab_counter']):.5f}"]
                     for r in rows(os.path.join(d, "protocol.csv"))])


def dt(d):
    def vs(z):
        return "-" if z != z else f"{z:+.2f}"
    return markdown(["phi", "D", "F_ex", "dt", "V", "vs dt 1e-3 (errors)", "run (t.u.)"],
                    [[f"{float(r['phi']):.3f}", g(r["D"]), g(r["F_ex"]), g(r["dt"]), pm(r["V"], r["V_err"]),
                      vs(float(r["sigmas_from_dt_1e-3"])), g(r["duration"])]
                     for r in rows(os.path.join(d, "dt_check.csv"))])


def transients(d):
    return markdown(["run", "steady from t", "travel before steady (d)", "V first tenth / steady / largest tenth"],
                    [[r["run"], g(r["steady_from_time"]),
                      f"{float(r['travel_before_steady']):.1f} of {float(r['travel_total']):.1f}",
                      f"{g(r['V_first_tenth'], 3)} / {g(r['V'], 3)} / {g(r['V_max_tenth'], 3)}"]
                     for r in rows(os.path.join(d, "transients.csv"))])


def bracket(r):
    lo, hi = float(r["F_rest"]), float(r["F_move"])
    if lo == 0:
        return f"< {g(hi)}"
    return f"> {g(lo)}" if hi == float("inf") else f"{g(lo)} .. {g(hi)}"


def yield_brackets(d):
    """The yield force's bracket per wall, packing and mu: over the packings (the mean V
    of the seeds, granudrag_tools.plots.yield_force) and, in brackets, each packing's own."""
    found = [r for name in ("yield_friction_quick.csv", "yield_gravity_quick.csv")
             if os.path.exists(os.path.join(d, name)) for r in rows(os.path.join(d, name))]
    if not found:
        raise FileNotFoundError("yield_*_quick.csv")
    lines = sorted({(r["wall"], r["phi"], r["g"]) for r in found}, key=lambda k: (k[2], k[1], k[0] == "bumpy"))
    mus = sorted({r["mu"] for r in found}, key=float)
    cells = []
    for wall, phi, grav in lines:
        row = [f"{wall}, {float(phi):.3f}" + (f", g {g(grav)}" if float(grav) else "")]
        for mu in mus:
            mine = [r for r in found if (r["wall"], r["phi"], r["g"], r["mu"]) == (wall, phi, grav, mu)]
            ens = [bracket(r) for r in mine if r.get("packing", "all") == "all"]
            each = [bracket(r) for r in mine if r.get("packing", "all") != "all"]
            row.append((f"**{ens[0]}**" if ens else "") + (f" ({'; '.join(each)})" if each else ""))
        cells.append(row)
    return markdown(["wall, phi"] + [f"mu {g(m)}" for m in mus], cells)


def yield_speeds(d):
    """V in the packing's frame (1e-3), mean over the packings +- its standard error (one
    packing: its block error); bold where the intruder moves by yield_force.py's
    criterion, "creep" where V is 3 errors above 0 but below the criterion's 1e-3."""
    out = []
    for name, grav in (("drag_yield_friction_quick.csv", ""), ("drag_yield_gravity_quick.csv", "1e-3")):
        path = os.path.join(d, name)
        if not os.path.exists(path):
            continue
        by = {}
        for r in rows(path):
            m = model_of(r)
            key = (f"{float(r['phi']):.3f}", m["wall"], g(m["mu"]), grav or "0", r["n_seeds"])
            by.setdefault(key, {})[float(r["F_ex"])] = (float(r["V"]), float(r["V_err"]))
        for key in sorted(by):
            cells = []
            for F in sorted(by[key]):
                V, e = by[key][F]
                cell = f"{1e3 * V:.3g} +- {1e3 * e:.2g}"
                if moving(V, e):
                    cell = f"**{cell}**"
                elif V > 3 * e:  # a creep below the criterion's speed
                    cell += " (creep)"
                cells.append(cell)
            out.append((list(key), sorted(by[key]), cells))
    if not out:
        raise FileNotFoundError("drag_yield_*_quick.csv")
    forces = sorted({F for _, fs, _ in out for F in fs})
    return markdown(["phi", "wall", "mu", "g", "packings"] + [f"F_ex {g(F)}" for F in forces],
                    [key + [c for F, c in zip(fs, cells)] for key, fs, cells in out])


def yield_drag(d):
    """The drag law above the yield force (drag_yield_drag.csv): V without friction and with
    mu 0.3, V_lab and <F_c> / F_ex with it, per F_ex; a speed at rest by yield_force.py's
    criterion (below 3 errors or below 1e-3) in units of 1e-5, "creep" where it is more than
    3 errors above 0."""
    def speed(V, e):
        if not moving(V, e):
            return f"({1e5 * V:.2g} +- {1e5 * e:.2g}) x 1e-5: at rest" + (" (creep)" if V > 3 * e else "")
        return f"{V:.4f} +- {e:.4f}"
    by = {}
    for r in rows(os.path.join(d, "drag_yield_drag.csv")):
        by.setdefault(float(r["F_ex"]), {})[model_of(r)["mu"]] = r
    cells = []
    for F in sorted(by):
        plain, fr = by[F].get(0.0), by[F].get(0.3)
        if plain is None or fr is None:
            continue
        cells.append([g(F), speed(float(plain["V"]), float(plain["V_err"])),
                      speed(float(fr["V"]), float(fr["V_err"])), f"{float(fr['V_lab']):.3g}",
                      f"{float(fr['F_c']) / F:.2f}", fr["n_seeds"]])
    return markdown(["F_ex", "V, mu 0", "V, mu 0.3", "V_lab, mu 0.3", "<F_c> / F_ex, mu 0.3", "packings"], cells)


JAMMED_ENERGY = 1e-12  # energy per grain above which a packing is jammed (jamming.py)


def readings_scan(d):
    """readings_jamming.csv grouped by (reading, phi): the packings' means and spreads."""
    groups = {}
    for r in rows(os.path.join(d, "readings_jamming.csv")):
        groups.setdefault((r["reading"], float(r["phi"])), []).append(r)
    return groups


def readings_jamming(d):
    cells = []
    for (name, phi), rs in sorted(readings_scan(d).items()):
        col = lambda k: [float(r[k]) for r in rs]  # noqa: E731
        z, e = col("contact_number"), col("energy_per_grain")
        jammed = sum(x > JAMMED_ENERGY for x in e)
        cells.append([name, f"{phi:.3f}", f"{sum(z) / len(z):.3f} ({min(z):.2f}-{max(z):.2f})",
                      f"{max(e):.1e}", f"{jammed} of {len(rs)}",
                      f"{sum(col('phi_core')) / len(rs):.4f}", f"{sum(col('q6_global')) / len(rs):.3f}",
                      f"{sum(col('crystal_fraction')) / len(rs):.3f}",
                      f"{sum(int(r['converged']) for r in rs)} of {len(rs)}"])
    return markdown(["reading", "phi", "z mean (range)", "largest e per grain", "jammed",
                     "phi of the core", "Q6", "crystal-like", "FIRE converged"], cells)


def readings_jamming_point(d):
    by = {}
    for (name, phi), rs in readings_scan(d).items():
        by.setdefault(name, []).append((phi, [float(r["energy_per_grain"]) > JAMMED_ENERGY for r in rs], rs))
    cells = []
    for name, pts in sorted(by.items()):
        pts.sort(key=lambda p: p[0])
        below = [p for p, j, _ in pts if not any(j)]
        above = [p for p, j, _ in pts if all(j)]
        lo = max([p for p in below if not above or p < min(above)], default=None)
        hi = min(above, default=None)
        core = {p: sum(float(r["phi_core"]) for r in rs) / len(rs) for p, _, rs in pts}
        cells.append([name, "-" if lo is None else f"{lo:.3f}", "-" if hi is None else f"{hi:.3f}",
                      "-" if hi is None else f"{core[hi]:.4f}",
                      "yes" if hi is not None and 0.632 <= hi <= 0.645 else "no"])
    return markdown(["reading", "largest phi with no packing jammed", "lowest phi with every packing jammed",
                     "phi of the core there", "phi_J in 0.632-0.645 (claim 7)"], cells)


def sweep_duration(name, F, phi=None, D=None, vary=None):
    """The run length of runs/sweeps/NAME.yaml at the force F_ex (of the case phi, D, for the
    entries conditioned on the normalised force, and the `vary` values): its overrides'
    run.duration, or that of the first force_overrides entry that holds."""
    path = os.path.join(gf.REPO, "runs", "sweeps", f"{name}.yaml")
    with open(path) as f:
        sw = sweeps.yaml.safe_load(f)
    Fn = F / physics.normaliser(phi, D) if phi is not None else float("nan")
    sets = {**(sw.get("overrides") or {}),
            **sweeps._force_override(sw.get("force_overrides") or [], F, Fn, vary or {}, path)}
    return float(sets["run.duration"])


def per_packing(d, name):
    """NAME_s1..3.csv (one packing each; NAME.csv where there is one packing) as
    {(phi, D, F_ex): {seed: row}}."""
    per = {}
    for s in (1, 2, 3):
        path = os.path.join(d, f"{name}_s{s}.csv")
        if os.path.exists(path):
            for r in rows(path):
                per.setdefault((float(r["phi"]), float(r["D"]), float(r["F_ex"])), {})[s] = r
    if not per:
        for r in rows(os.path.join(d, f"{name}.csv")):
            per.setdefault((float(r["phi"]), float(r["D"]), float(r["F_ex"])), {})[1] = r
    return per


def packings_table(d, sweep, cases=True):
    """Claim 3 (i)'s criterion per force (READINGS.md: V > 3 errors and travel >= 1 d, per
    packing): each packing's V (steady window, packing's frame) with its travel over the
    run (V_run x the run's length), the whole-run lab-frame V beside it, how many move."""
    cells = []
    for (phi, D, F), by in sorted(per_packing(d, sweep).items()):
        moving_n, texts, labs = 0, [], []
        T = sweep_duration(sweep, F, phi, D)
        for s, r in sorted(by.items()):
            V, e, Vr = float(r["V"]), float(r["V_err"]), float(r["V_run"])
            travel = Vr * T
            ok = V > 3 * e and travel >= 1.0
            moving_n += ok
            # Below 1 d cut (not rounded) to two decimals, so that a packing short of the
            # criterion's 1 d never reads "1"; one decimal up to 10 d.
            dist = (f"{int(travel * 100) / 100:.2f}" if abs(travel) < 1
                    else f"{travel:.1f}" if abs(travel) < 10 else f"{travel:.0f}")
            texts.append(f"s{s}: {V:.3g} +- {e:.2g} ({dist} d){'' if ok else ' held'}")
            labs.append(f"{float(r['V_lab_run']):.3g}")
        head = [f"{phi:.4g}", g(D), g(F), g(F / physics.normaliser(phi, D), 3)] if cases else [g(F)]
        cells.append(head + ["; ".join(texts), " / ".join(labs), f"{moving_n} of {len(by)}"])
    head = ["phi", "D", "F_ex", "F_norm"] if cases else ["F_ex"]
    return markdown(head + ["V per packing (travel over the run)", "V_lab over the whole run",
                            "packings moving"], cells)


# Claim 3 (i) per reading: at phi 0.635, D 1 (one case, the rows by F_ex) and above jamming.
readings_plateau = functools.partial(packings_table, sweep="readings_plateau", cases=False)
readings_plateau_compress = functools.partial(packings_table, sweep="readings_plateau_compress", cases=False)


def readings_equal_distance(d):
    """The default reading at phi 0.62, D 1 (its own jamming point) beside the bumpy wall at
    0.635 (readings_plateau.csv): V over the packings at the same F_ex, and their ratio."""
    bumpy = {float(r["F_ex"]): r for r in rows(os.path.join(d, "readings_plateau.csv"))}
    cells = []
    for r in rows(os.path.join(d, "readings_equal_distance.csv")):
        F, V, e = float(r["F_ex"]), float(r["V"]), float(r["V_err"])
        b = bumpy.get(F)
        ratio = "-" if b is None or float(b["V"]) <= 0 else f"{V / float(b['V']):.2f}"
        cells.append([g(F), f"{pm(V, e)} ({r['n_seeds']})", "-" if b is None else pm(float(b["V"]), float(b["V_err"])),
                      ratio])
    return markdown(["F_ex", "V, default, phi 0.62 (packings)", "V, bumpy, phi 0.635", "ratio"], cells)


def readings_collision(d, sweep):
    """Claim 1d: the drag over Eq. 5 ((1 + e) m_r (D + 1)^2 phi V^2, e the grain pair's) at
    the measured V, in the packing's frame (V) and in the lab (V_lab), criterion 0.7-1.4."""
    cells = []
    for r in rows(os.path.join(d, f"{sweep}.csv")):
        phi, D, F = float(r["phi"]), float(r["D"]), float(r["F_ex"])
        V, e, VL = float(r["V"]), float(r["V_err"]), float(r["V_lab"])
        pack = F / float(r["collision_model_F"])
        lab = F / float(physics.collision_model(VL, phi, D, float(r["restitution"])))
        verdict = lambda x: "pass" if 0.7 <= x <= 1.4 else "fail"  # noqa: E731
        cells.append([f"{phi:.3f}", g(D), g(F / physics.normaliser(phi, D), 3), pm(V, e), f"{VL:.4g}",
                      f"{pack:.2f} ({verdict(pack)})", f"{lab:.2f} ({verdict(lab)})"])
    return markdown(["phi", "D", "F_norm", "V (packings)", "V_lab", "F / Eq. 5, packing's frame",
                     "F / Eq. 5, lab frame"], cells)


def readings_zeta(d, sweep):
    """Claim 5: V at zeta 1 and 10 over V at zeta 0.1, same force (criterion: 0.35-0.65 and
    <= 0.1)."""
    by = {}
    for r in rows(os.path.join(d, f"{sweep}.csv")):
        by.setdefault((float(r["phi"]), float(r["D"]), float(r["F_ex"])), {})[round(float(r["zeta"]), 6)] = r
    cells = []
    for (phi, D, F), z in sorted(by.items()):
        if 0.1 not in z:
            continue
        V0 = float(z[0.1]["V"])
        texts = [pm(float(z[k]["V"]), float(z[k]["V_err"])) if k in z else "-" for k in (0.1, 1.0, 10.0)]
        r1 = float(z[1.0]["V"]) / V0 if 1.0 in z else float("nan")
        r10 = float(z[10.0]["V"]) / V0 if 10.0 in z else float("nan")
        cells.append([f"{phi:.3f}", g(D), g(F / physics.normaliser(phi, D), 3)] + texts +
                     [f"{r1:.2f} ({'pass' if 0.35 <= r1 <= 0.65 else 'fail'})",
                      f"{r10:.3f} ({'pass' if r10 <= 0.1 else 'fail'})"])
    return markdown(["phi", "D", "F_norm", "V, zeta 0.1", "V, zeta 1", "V, zeta 10", "V(1) / V(0.1)",
                     "V(10) / V(0.1)"], cells)


def readings_linear(d, sweep):
    """Claim 1b: the local exponent d ln F / d ln V between successive forces (packings'
    mean V), criterion 0.8-1.2 throughout."""
    by = {}
    for r in rows(os.path.join(d, f"{sweep}.csv")):
        by.setdefault((float(r["phi"]), float(r["D"])), []).append((float(r["F_ex"]), float(r["V"]), float(r["V_err"])))
    cells = []
    for (phi, D), pts in sorted(by.items()):
        pts.sort()
        exps = [math.log(F2 / F1) / math.log(V2 / V1) for (F1, V1, _), (F2, V2, _) in zip(pts, pts[1:])
                if V1 > 0 and V2 > V1]
        ok = bool(exps) and len(exps) == len(pts) - 1 and all(0.8 <= x <= 1.2 for x in exps)
        cells.append([f"{phi:.3f}", g(D), f"{pts[0][1]:.3g}-{pts[-1][1]:.3g}",
                      ", ".join(f"{x:.2f}" for x in exps) or "-", "pass" if ok else "fail"])
    return markdown(["phi", "D", "V range", "local exponents, slow to fast", "0.8-1.2 throughout"], cells)


TABLES = {"protocol": protocol, "dt": dt, "transients": transients,
          "yield_brackets": yield_brackets, "yield_speeds": yield_speeds, "yield_drag": yield_drag,
          "readings_jamming": readings_jamming, "readings_jamming_point": readings_jamming_point,
          "readings_plateau": readings_plateau, "readings_plateau_compress": readings_plateau_compress,
          "readings_equal_distance": readings_equal_distance,
          # Claims 3 (i) above jamming, 1d, 5 and 1b per reading: the same table of another
          # sweep's runs.
          **{f"readings_{claim}_{reading}": functools.partial(fn, sweep=f"readings_{claim}_{reading}")
             for claim, fn in (("yield", packings_table), ("collision", readings_collision),
                               ("zeta", readings_zeta), ("linear", readings_linear))
             for reading in ("bumpy", "compress")}}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("docs")
    ap.add_argument("--fill", default="")
    a = ap.parse_args()
    made = {}
    for name, fn in TABLES.items():
        try:
            made[name] = "\n".join(fn(a.docs))
        except FileNotFoundError:
            continue
        print(f"<!-- table {name} -->\n{made[name]}\n<!-- end -->\n")
    if a.fill:
        text = open(a.fill).read()
        for name, table in made.items():
            text = re.sub(rf"<!-- table {name} -->\n.*?<!-- end -->",
                          lambda m, t=table, n=name: f"<!-- table {n} -->\n{t}\n<!-- end -->", text, flags=re.S)
        open(a.fill, "w").write(text)


if __name__ == "__main__":
    main()
