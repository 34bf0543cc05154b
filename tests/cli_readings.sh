#!/usr/bin/env bash
# The readings of the paper's protocol through the command line: a packing by compression
# and one with the wall at the grains' centres, each measured by `analyze --profile`. The
# compressed packing has the config's exact N and phi; with the contact at the centre the
# wall's surface is at R + 1/2, so the grains' volume over the cylinder they fill is
# N (pi/6) / (pi (R + 1/2)^2 Lx - (pi/6) D^3) (to rounding), and a run that does not say
# wall_contact = centre is refused that packing.
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"
fail() { echo "FAIL: $*"; cat out.txt 2> /dev/null || true; exit 1; }
json() { /usr/bin/python3 -c "import json, sys; print(json.load(open('$1'))['$2'])"; }

"$bin" pack "$config" -o c.h5 --set packing.protocol=compress --set packing.start_phi=0.4 \
  --set packing.stages=4 > out.txt 2>&1 || fail "compress pack"
grep -q "compression from phi 0.4 in 4 stages" out.txt || fail "the protocol is not reported"
"$bin" analyze c.h5 --profile --json > c.json || fail "analyze --profile"
n=$(json c.json N)
[ "$n" = 686 ] || fail "N = $n, the config's 686"
/usr/bin/python3 - << PY || fail "compressed packing's measured phi"
import json, math
j = json.load(open("c.json"))
free = math.pi * 4**2 * 12 - math.pi / 6 * 2**3
assert abs(j["phi_measured"] - 686 * math.pi / 6 / free) < 1e-9 * j["phi_measured"], j["phi_measured"]
assert j["wall_surface_radius"] == 4.0 and 0 <= j["crystal_fraction"] <= 1 and j["converged"], j
assert len(j["profile"]["phi"]) == 40 and j["profile"]["rho_hi"][-1] == 4.0
PY

"$bin" pack "$config" -o w.h5 --set system.wall_contact=centre > out.txt 2>&1 || fail "centre pack"
grep -q "its surface at 4.5" out.txt || fail "the wall's surface is not reported"
"$bin" analyze w.h5 --profile --json > w.json
/usr/bin/python3 - << PY || fail "centre packing's measured phi"
import json, math
j = json.load(open("w.json"))
free = math.pi * 4.5**2 * 12 - math.pi / 6 * 2**3
assert j["N"] == 686 and abs(j["phi_measured"] - 686 * math.pi / 6 / free) < 1e-9, j["phi_measured"]
assert j["wall_surface_radius"] == 4.5
PY
rc=0
"$bin" run "$config" -o r.h5 --set packing.from=w.h5 > out.txt 2>&1 || rc=$?
[ "$rc" = 2 ] || fail "a run along the surface-contact wall from the centre packing: exit $rc, not 2"
grep -q "wall_contact" out.txt || fail "the refusal does not name wall_contact"
"$bin" run "$config" -o r.h5 --set packing.from=w.h5 --set system.wall_contact=centre --set run.steps=500 \
  > out.txt 2>&1 || fail "the run along the centre-contact wall"
echo PASS
