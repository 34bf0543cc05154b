#!/usr/bin/env bash
# `granudrag analyze` on a real run (pack, run, analyze) against a direct computation from
# the run's own record (tests/analysis_reference.py), and its three forms (HDF5 attributes,
# JSON, --fields) against each other. Skipped (77) without h5py and numpy.
set -euo pipefail
bin=$(realpath "$1") config=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
/usr/bin/python3 -c "import h5py, numpy" 2> /dev/null || { echo "SKIP: /usr/bin/python3 lacks h5py or numpy"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$bin" pack "$config" -o pack.h5 > /dev/null
"$bin" run "$config" -o run.h5 --set packing.from=pack.h5 --set run.steps=30000 > /dev/null
# Thresholds low enough (1.1 V on, 1.0 V off) that the velocity's slow fluctuations in this
# small system make an interval.
"$bin" analyze run.h5 --json --pdf --spectrum --segments --on 1.1 --off 1.0 --min-duration 0.05 \
  -o analysis.h5 > summary.json
"$bin" analyze --fields --json > fields.json
/usr/bin/python3 "$here/analysis_reference.py" run.h5 analysis.h5 summary.json fields.json
