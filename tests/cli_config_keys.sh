#!/usr/bin/env bash
# cli.config_keys: `granudrag config --keys --json` is valid JSON listing every key of the
# resolved example config (CONFIG, through `granudrag config`) once, with the fields of
# src/cli/config_command.hpp and the roles the resume check, the drag table and the
# sweep workflow rely on; `--keys` as text names every key too; docs/USAGE.md's table of
# defaults (beside CONFIG's folder) agrees with it; misuse exits 2.
#   cli_config_keys.sh BIN CONFIG
set -euo pipefail
source "$(dirname "$0")/cli_lib.sh"
cli_setup "$1" "$2"

"$bin" config --keys --json > keys.json || fail "config --keys --json exited $?"
"$bin" config "$config" > resolved.toml || fail "config $config exited $?"
"$bin" config --keys > keys.txt || fail "config --keys exited $?"

/usr/bin/python3 - keys.json resolved.toml keys.txt "$(dirname "$config")/../docs/USAGE.md" <<'PY' || fail "the key listing (above)"
import json, sys, tomllib
keys = json.load(open(sys.argv[1]))
resolved = tomllib.load(open(sys.argv[2], "rb"))
text = open(sys.argv[3]).read()
bad = []
assert isinstance(keys, list), "not a JSON array"
by = {}
for k in keys:
    for f in ("key", "type", "default", "required", "roles", "description"):
        if f not in k:
            bad.append(f"{k.get('key')}: no '{f}'")
    if k["key"] in by:
        bad.append(f"{k['key']} listed twice")
    by[k["key"]] = k
flat = {f"{s}.{n}": v for s, t in resolved.items() for n, v in t.items()}
if set(flat) != set(by):
    bad.append(f"keys of the config but not listed: {sorted(set(flat) - set(by))}; "
               f"listed but not in the config: {sorted(set(by) - set(flat))}")
types = {bool: "boolean", int: "integer", float: "float", str: "string", list: "vector"}
for name, v in flat.items():
    k = by.get(name)
    if not k:
        continue
    if types[type(v)] != k["type"]:
        bad.append(f"{name}: type {k['type']}, the config holds {v!r}")
    if k["type"] in ("float", "integer") and not all(f in k for f in ("min", "max")):
        bad.append(f"{name}: a number without min and max")
    if name not in text:
        bad.append(f"{name}: not in the text listing")
def role(r):
    return [k["key"] for k in keys if r in k["roles"]]
want = {
    "resume": ["run.steps", "run.duration", "run.threads", "output.checkpoint_every",
               "packing.tolerance", "packing.max_iterations", "packing.from"],
    "model": ["system.radius", "system.length", "system.wall", "system.wall_contact", "contact.k",
              "contact.zeta", "contact.friction", "contact.tangential_stiffness",
              "contact.tangential_damping", "drive.counterforce", "drive.gravity", "run.dt",
              "packing.protocol", "packing.start_phi", "packing.stages"],
    "packing": ["system.phi", "system.intruder_diameter", "system.radius", "system.length",
                "system.wall", "system.wall_contact", "run.seed", "packing.tolerance",
                "packing.max_iterations", "packing.from", "packing.protocol", "packing.start_phi",
                "packing.stages"],
    "point": ["system.phi", "system.intruder_diameter", "drive.force"],
    "tuning": ["run.threads", "engine.skin"],
    "output": ["output.sample_every", "output.snapshot_every", "output.checkpoint_every"],
}
for r, ks in want.items():
    if role(r) != ks:
        bad.append(f"role {r}: {role(r)}, expected {ks}")
if by["run.dt"]["default"] != 0.001 or by["system.phi"]["default"] is not None \
        or not by["system.phi"]["required"] or by["system.wall"].get("choices") != \
        ["smooth", "bumpy"] or by["engine.skin"]["max"] != 1.0:
    bad.append(f"defaults or ranges: {by['run.dt']}, {by['system.phi']}, {by['system.wall']}")
# docs/USAGE.md's table of keys and defaults: `name` (default ...) in the row of [section];
# every key of the section named in its row.
import re
readme = open(sys.argv[4]).read()
rows = re.findall(r"^\| `\[(\w+)\]` \| (.*) \|$", readme, re.M)
if len(rows) != len({k.split(".")[0] for k in by}):
    bad.append(f"USAGE: {len(rows)} section rows in the key table")
for sec, cells in rows:
    for k in keys:
        if k["key"].startswith(sec + ".") and f"`{k['key'].split('.', 1)[1]}`" not in cells:
            bad.append(f"USAGE: {k['key']} is not in the key table")
    for name, d in re.findall(r"`(\w+)` \((\[[^\]]*\]|[^:;),]*)", cells):
        k = by.get(f"{sec}.{name}")
        if k is None:
            bad.append(f"USAGE: {sec}.{name} is not a key")
        elif d == "required":
            if not k["required"]:
                bad.append(f"USAGE: {sec}.{name} is not required")
        elif not d.startswith("one "):
            want = tomllib.loads(f"v = {d}")["v"]
            if want != k["default"]:
                bad.append(f"USAGE: {sec}.{name} ({d}), default {k['default']!r}")
for b in bad:
    print("  " + b)
sys.exit(1 if bad else 0)
PY

# --json needs --keys; --keys takes no config; config needs one or the other: exit 2.
for args in "--json" "--keys $config" "" "--keys --set run.seed=2"; do
  rc=0
  # shellcheck disable=SC2086
  "$bin" config $args > out.txt 2> err.txt || rc=$?
  [ "$rc" -eq 2 ] || fail "config $args: exit $rc, expected 2"
done
echo "ok: $(grep -c '"key"' keys.json) keys"
