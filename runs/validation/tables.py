#!/usr/bin/python3
"""runs/validation/tables.py: the markdown tables of docs/validation/VALIDATION.md from its
CSV files, so the report's numbers are the files' numbers.

    /usr/bin/python3 runs/validation/tables.py docs/validation [--fill VALIDATION.md]

Prints each table; with --fill, replaces the report's table blocks (the lines between
`<!-- table NAME -->` and `<!-- end -->`) with them.
"""
import argparse
import csv
import os
import re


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


TABLES = {"protocol": protocol, "dt": dt, "transients": transients}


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
