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


def protocol(d):
    out = []
    for r in rows(os.path.join(d, "protocol.csv")):
        out.append(f"| {g(r['F_ex'])} | {float(r['V_plain']):.5f} +- {float(r['V_plain_err']):.5f} | "
                   f"{float(r['V_counter']):.5f} +- {float(r['V_counter_err']):.5f} | "
                   f"{float(r['difference_sigmas']):+.2f} errors | {float(r['V_lab_plain']):.5f} / "
                   f"{float(r['V_lab_counter']):.5f} |")
    return ["| F_ex | V plain drive | V counterforce | difference | V_lab plain / counterforce |",
            "| --- | --- | --- | --- | --- |"] + out


def dt(d):
    out = []
    for r in rows(os.path.join(d, "dt_check.csv")):
        z = float(r["sigmas_from_dt_1e-3"])
        out.append(f"| {float(r['phi']):.3f} | {g(r['D'])} | {g(r['F_ex'])} | {g(r['dt'])} | "
                   f"{float(r['V']):.5f} +- {float(r['V_err']):.5f} | "
                   f"{'reference' if r['passes'] == 'ref' else ('-' if z != z else f'{z:+.2f}')} | "
                   f"{g(r['duration'])} |")
    return ["| phi | D | F_ex | dt | V | vs dt 1e-3 (errors) | run (t.u.) |",
            "| --- | --- | --- | --- | --- | --- | --- |"] + out


def transients(d):
    out = []
    for r in rows(os.path.join(d, "transients.csv")):
        out.append(f"| {r['run']} | {g(r['steady_from_time'])} | {float(r['travel_before_steady']):.1f} of "
                   f"{float(r['travel_total']):.1f} | {g(r['V_first_tenth'], 3)} / {g(r['V'], 3)} / "
                   f"{g(r['V_max_tenth'], 3)} |")
    return ["| run | steady from t | travel before steady (d) | V first tenth / steady / largest tenth |",
            "| --- | --- | --- | --- |"] + out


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
