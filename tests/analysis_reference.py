#!/usr/bin/python3
"""tests/analysis_reference.py RUN.h5 ANALYSIS.h5 SUMMARY.json FIELDS.json

The analysis of a real run file checked against a direct computation from the run's own
record with numpy (cli.analysis_reference): the packing frame, V as the travel over the
steady window, the plausibility of the MSER cut, the moments and histogram of P(dx), the
Welch spectrum and the stick-slip intervals; and the output schema (`analyze --fields
--json`): each group's HDF5 attributes and JSON members are exactly its listed fields, of
the listed types, with the same values. Exit 0 when all agree, 1 with the first
difference named."""
import json
import sys

import h5py
import numpy as np

run, ana = h5py.File(sys.argv[1], "r"), h5py.File(sys.argv[2], "r")
js = json.load(open(sys.argv[3]))  # its numbers have 10 digits: compare the file's
summary = ana["summary"].attrs
failures = []


def check(what, got, want, rtol=1e-10, atol=0.0):
    got, want = np.asarray(got, float), np.asarray(want, float)
    if got.shape != want.shape or not np.allclose(got, want, rtol=rtol, atol=atol):
        failures.append(f"{what}: analysis {got if got.size < 6 else got[:6]} vs direct {want if want.size < 6 else want[:6]}")


# The packing frame: the intruder's x less the grains' centre of mass, both unwrapped.
t = run["observables/intruder/position/time"][:]
x_lab = run["observables/intruder/position/value"][:, 0]
v_lab = run["observables/intruder/velocity/value"][:, 0]
x = x_lab - run["observables/grains/center_of_mass/position/value"][:, 0]
v = v_lab - run["observables/grains/center_of_mass/velocity/value"][:, 0]
i0 = int(np.searchsorted(run["observables/intruder/position/step"][:], summary["steady_from_step"]))
check("steady series x (packing frame)", ana["series/x"][:], x[i0:], rtol=1e-13, atol=1e-13)
check("steady series v_x", ana["series/vx"][:], v[i0:], rtol=1e-13, atol=1e-13)

# V: the mean of the interval velocities over the steady window is its travel over its time.
check("V", summary["V"], (x[-1] - x[i0]) / (t[-1] - t[i0]))
check("V_lab", summary["V_lab"], (x_lab[-1] - x_lab[i0]) / (t[-1] - t[i0]))
check("JSON V", js["V"], summary["V"], rtol=1e-9)
check("steady intervals", summary["steady_samples"], len(t) - i0 - 1, rtol=0)
# The cut is plausible: the run starts from rest, so it drops a transient (the mean velocity
# before the cut is below V), and MSER keeps at least half of the series.
if not (0 < i0 <= len(t) // 2):
    failures.append(f"MSER cut at sample {i0} of {len(t)}: not within (0, n/2]")
if not np.mean(v[: max(i0, 1)]) < summary["V"]:
    failures.append("the mean velocity before the cut is not below V: no transient was dropped")

# P(dx) over the lag: moments and histogram.
pdf = ana["pdf"].attrs
L = int(pdf["lag_samples"])
dx = x[i0 + L:] - x[i0:-L]
check("pdf count", pdf["count"], len(dx), rtol=0)
m = dx.mean()
k2, k3, k4 = (np.mean((dx - m) ** p) for p in (2, 3, 4))
check("pdf mean", pdf["mean"], m)
check("pdf variance", pdf["variance"], k2, rtol=1e-8)
check("pdf skewness", pdf["skewness"], k3 / k2 ** 1.5, rtol=1e-7)
check("pdf excess kurtosis", pdf["excess_kurtosis"], k4 / k2 ** 2 - 3, rtol=1e-7)
edges = ana["pdf/bin_edges"][:]
counts, _ = np.histogram(dx, bins=edges)
check("pdf density", ana["pdf/density"][:], counts / (len(dx) * np.diff(edges)), rtol=1e-12)
iqr = np.subtract(*np.percentile(dx, [75, 25]))
width = 2 * iqr * len(dx) ** (-1 / 3)  # Freedman-Diaconis: the bin count within one
nb = len(edges) - 1
if abs(nb - (dx.max() - dx.min()) / width) > 1.5:
    failures.append(f"{nb} bins where Freedman-Diaconis gives {(dx.max() - dx.min()) / width:.2f}")

# The Welch spectrum of v_x (spectrum.hpp's definition, written out again).
sp = ana["spectrum"]
Ls = int(sp.attrs["segment_samples"])
dt = (t[-1] - t[i0]) / (len(t) - i0 - 1)
vs = v[i0:]
w = np.sin(np.pi * np.arange(Ls) / Ls) ** 2
U = np.mean(w * w)
c = np.full(Ls // 2 + 1, 2.0)
c[0] = c[-1] = 1.0
starts = range(0, len(vs) - Ls + 1, Ls // 2)
S = np.mean([c * dt * np.abs(np.fft.rfft((vs[a:a + Ls] - vs[a:a + Ls].mean()) * w)) ** 2 / (Ls * U)
             for a in starts], axis=0)
check("spectrum segments", sp.attrs["segments"], len(starts), rtol=0)
check("spectrum frequency", ana["spectrum/frequency"][:], np.arange(Ls // 2 + 1) / (Ls * dt), rtol=1e-9)
check("spectrum psd", ana["spectrum/psd"][:], S, rtol=1e-9, atol=1e-12 * S.max())
check("spectrum variance", sp.attrs["variance"], np.var(vs), rtol=1e-9)

# Stick-slip intervals: centred moving average, hysteresis thresholds (segments.hpp).
sg = ana["segments"].attrs
half = int(np.floor(0.1 / dt / 2 + 0.5 - 1e-9))  # --smooth 0.1
n = len(vs)
s = np.array([vs[max(0, i - half):min(n, i + half + 1)].mean() for i in range(n)])
on, off = sg["on"], sg["off"]
ts = t[i0:]
xs = x[i0:]
found, i = [], 0
while i < n:
    if not s[i] > off:
        i += 1
        continue
    j = i
    while j < n and s[j] > off:
        j += 1
    if (s[i:j] > on).any() and ts[j - 1] - ts[i] >= 0.05:  # --min-duration 0.05, no gaps merged
        found.append((ts[i], ts[j - 1], xs[j - 1] - xs[i]))
    i = j
check("segments count", sg["count"], len(found), rtol=0)
if found:
    f = np.array(found)
    check("segment starts", ana["segments/start"][:], f[:, 0], rtol=1e-12)
    check("segment ends", ana["segments/end"][:], f[:, 1], rtol=1e-12)
    check("segment displacements", ana["segments/displacement"][:], f[:, 2], rtol=1e-9, atol=1e-12)
    check("active fraction", sg["active_fraction"], np.sum(f[:, 1] - f[:, 0]) / (ts[-1] - ts[0]))
if not found:
    failures.append("no interval: the segmentation is not exercised")

# The schema: one list, three forms.
fields = json.load(open(sys.argv[4]))
groups = {}
for fd in fields:
    groups.setdefault(fd["group"], []).append(fd)
for g, fs in groups.items():
    names = [fd["name"] for fd in fs]
    attrs = ana[g].attrs
    obj = {k: v for k, v in js.items() if k not in groups} if g == "summary" else js.get(g, {})
    if sorted(attrs.keys()) != sorted(names):
        failures.append(f"/{g} attributes {sorted(set(attrs.keys()) ^ set(names))} differ from the field list")
    if list(obj.keys()) != names:
        failures.append(f"JSON {g}: members {list(obj.keys())} are not the field list {names}")
    for fd in fs:
        n, want = fd["name"], fd["type"]
        if n not in attrs or n not in obj:
            continue
        a, j = attrs[n], obj[n]
        a = a.decode() if isinstance(a, bytes) else a
        ok = {"bool": isinstance(j, bool) and int(a) in (0, 1) and int(a) == int(j),
              "int": isinstance(j, int) and not isinstance(j, bool) and np.issubdtype(type(a), np.integer) and int(a) == j,
              "number": (j is None and not np.isfinite(a)) or (isinstance(j, (int, float)) and not isinstance(j, bool)
                                                              and np.isclose(float(a), j, rtol=1e-9, atol=0.0)),
              "text": isinstance(j, str) and isinstance(a, str) and a == j}[want]
        if not ok:
            failures.append(f"{g}.{n} ({want}): HDF5 {a!r} vs JSON {j!r}")
for g in ("summary", "pdf", "spectrum", "autocorrelation", "segments"):
    if g not in groups:
        failures.append(f"--fields lists no group {g}")

print(f"V {summary['V']:.6g} over samples {i0}..{len(t) - 1}; pdf of {len(dx)} dx, skewness {pdf['skewness']:.4g}; "
      f"spectrum of {len(starts)} segments; {len(found)} intervals")
for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
