"""granudrag_tools.validation.tables: the markdown tables of docs/validation/VALIDATION.md and
docs/yield/YIELD.md from their CSV files, so the reports' numbers are the files' numbers.

    python/run validation.tables docs/validation [--fill VALIDATION.md]
    python/run validation.tables docs/yield [--fill YIELD.md]
    python/run validation.tables docs/validation --fill docs/validation/READINGS.md

Prints each table; with --fill, replaces the report's table blocks (the lines between
`<!-- table NAME -->` and `<!-- end -->`) with them.
"""
import argparse
import csv
import os
import re
import sys

from .. import files as gf, sweeps
from ..physics import model_of, moving


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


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


def sweep_duration(name, F):
    """The run length of runs/sweeps/NAME.yaml at the force F_ex: its overrides' run.duration,
    or that of the first force_overrides entry that holds (by F_ex; F_norm is not used)."""
    path = os.path.join(gf.REPO, "runs", "sweeps", f"{name}.yaml")
    with open(path) as f:
        sw = sweeps.yaml.safe_load(f)
    sets = {**(sw.get("overrides") or {}),
            **sweeps._force_override(sw.get("force_overrides") or [], F, float("nan"), {}, path)}
    return float(sets["run.duration"])


def readings_plateau(d):
    """Claim 3 (i) and 2b under the bumpy wall: per force, each packing's V (steady window,
    packing's frame) with the criterion of READINGS.md (V > 3 errors and travel >= 1 d),
    the whole-run lab-frame V beside it, and how many packings move."""
    per = {}
    for s in (1, 2, 3):
        path = os.path.join(d, f"readings_plateau_s{s}.csv")
        if os.path.exists(path):
            for r in rows(path):
                per.setdefault(float(r["F_ex"]), {})[s] = r
    if not per:  # one packing so far: the ensemble table is that packing's
        for r in rows(os.path.join(d, "readings_plateau.csv")):
            per.setdefault(float(r["F_ex"]), {})[1] = r
    cells = []
    for F, by in sorted(per.items()):
        moving, texts, labs = 0, [], []
        for s, r in sorted(by.items()):
            V, e, Vr = float(r["V"]), float(r["V_err"]), float(r["V_run"])
            travel = Vr * sweep_duration("readings_plateau", F)
            ok = V > 3 * e and travel >= 1.0
            moving += ok
            texts.append(f"s{s}: {V:.3g} +- {e:.2g} ({travel:.0f} d){'' if ok else ' held'}")
            labs.append(f"{float(r['V_lab_run']):.3g}")
        cells.append([g(F), "; ".join(texts), " / ".join(labs), f"{moving} of {len(by)}"])
    return markdown(["F_ex", "V per packing (travel over the run)", "V_lab over the whole run",
                     "packings moving"], cells)


TABLES = {"protocol": protocol, "dt": dt, "transients": transients,
          "yield_brackets": yield_brackets, "yield_speeds": yield_speeds, "yield_drag": yield_drag,
          "readings_jamming": readings_jamming, "readings_jamming_point": readings_jamming_point,
          "readings_plateau": readings_plateau}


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
