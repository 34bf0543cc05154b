#!/usr/bin/env bash
# runs/validation/collect.sh: docs/validation/'s tables and figures from the finished
# validation sweeps (runs/sweeps/validation_*.yaml) under OUTDIR/SCALE, and docs/yield/'s
# from the yield-force sweeps (runs/sweeps/yield_*.yaml; YIELD_DOCS overrides the folder).
#
#   runs/validation/collect.sh [GRANUDRAG [OUTDIR [SCALE]]]
#     defaults: build/release/granudrag, runs/out, full
#
# The LAMMPS comparison and the jamming scan run their codes themselves
# (granudrag_tools.validation.lammps_drag, jamming.py); run_all.sh calls all of it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gd=$(realpath "${1:-$root/build/release/granudrag}")
out=$(realpath "${2:-$root/runs/out}")
scale=${3:-full}
docs=${DOCS:-$root/docs/validation}
py=$root/python/run  # granudrag_tools with the interpreter that has numpy, h5py, matplotlib
mkdir -p "$docs"
base=$out/$scale
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if [ -d "$base/validation_dt/runs" ]; then
  # The points of the earlier table that these runs do not cover stay (a partial rerun).
  keep=()
  [ -e "$docs/dt_check.csv" ] && cp "$docs/dt_check.csv" "$work/dt_check_before.csv" && keep=(--keep "$work/dt_check_before.csv")
  "$py" validation.dt_check "$gd" "$base/validation_dt/runs" "${keep[@]}" --csv "$docs/dt_check.csv" \
    --png "$docs/dt_check.png"
fi
if [ -d "$base/validation_protocol/runs" ]; then
  "$py" validation.protocol "$gd" "$base/validation_protocol/runs" --csv "$docs/protocol.csv"
fi
# runs_of SWEEP [GLOB]: the finished runs of a validation sweep into the array `runs`,
# leaving out those whose path matches GLOB; returns 1 when there are none.
runs_of() {
  runs=()
  local r
  for r in "$base/$1"/runs/*.h5; do
    [ -e "$r" ] || continue
    # shellcheck disable=SC2254
    case "$r" in ${2:-/}) ;; *) runs+=("$r") ;; esac
  done
  [ ${#runs[@]} -gt 0 ]
}

# drag_table NAME [OPTION...]: the drag table of `runs` as DEST/NAME.csv and NAME.txt
# (DEST: $dest, default docs/validation), its HDF5 file (which the figures read) as
# $work/NAME.h5.
drag_table() {
  local name=$1 to=${dest:-$docs}
  shift
  "$gd" drag-table "${runs[@]}" -o "$to/$name.csv" --h5 "$work/$name.h5" "$@" --force | grep -v "^wrote " > "$to/$name.txt"
}

# Normalised drag 0.5 is left out: at D 3 and 5 it pushes grains through the wall, at
# D 1 (F_ex 0.6) the intruder runs at V ~ 4, beyond what k = 1 contacts stop.
if runs_of validation_fig2 '*_D1_F0.6_s*.h5'; then
  # drag_fig2.* from the quick scale, drag_fig2_full.* from the full one (D 1, 3, 5 at
  # phi 0.60: the collapse by (D + 1)^2).
  name=drag_fig2$([ "$scale" = quick ] || echo "_$scale")
  drag_table "$name"
  "$py" plots.drag_law "$docs/$name.csv" "$work/$name.h5" -o "$docs/$name.png" \
    --title "Drag below jamming (packing's frame)"
fi
if runs_of validation_fig3; then
  # Claims 2a, 2c and 3 at and above jamming: D 3 and 5 at phi 0.635, D 5 at 0.640 and
  # 0.645 (the drag against phi, and at 0.645 the force that moves the intruder).
  drag_table drag_fig3
  "$py" plots.drag_law "$docs/drag_fig3.csv" "$work/drag_fig3.h5" -o "$docs/drag_fig3.png" \
    --title "Drag at and above jamming (packing's frame)"
fi
if runs_of validation_fig7; then
  # Claim 5 (Fig. 7): zeta 0.1, 1, 10 at phi 0.60 and 0.62, D 5 against each one's linear law.
  drag_table drag_zeta --allow-mixed
  "$py" plots.zeta "$docs/drag_zeta.csv" -o "$docs/drag_zeta.png" \
    --title "phi 0.60 and 0.62, D 5: the drag at three zeta (packing's frame)"
fi
if runs_of validation_yield; then
  # Claim (i) at phi 0.645, D 5: the drag table (V in the packing's frame beside V_lab)
  # and the yield-force bracket of granudrag_tools.plots.yield_force.
  drag_table drag_yield
  "$py" plots.yield_force "$docs/drag_yield.csv" -o "$work/yield.png" \
    --title "Yield force, phi 0.645, D 5"
  cp "$work/yield.csv" "$docs/yield_bracket.csv"
fi
# F_ex 0.5 is left out: V ~ 4 there, beyond the speeds at which k = 1 contacts stop the
# intruder (VALIDATION.md, the plateau section).
if runs_of validation_plateau '*_F0.5_s*.h5'; then
  # The D = 1 plateau at phi 0.635 (Figs. 3-6): the drag with both log-law readings, and
  # per run the moments of P(dx) at lag 0.1 and the stick-slip intervals, from the
  # analyses the sweep made with its analysis options.
  drag_table drag_plateau
  "$py" plots.drag_law "$docs/drag_plateau.csv" "$work/drag_plateau.h5" -o "$docs/drag_plateau.png" \
    --log-law --title "phi 0.635, D 1: the plateau (packing's frame)"
  analyses=()
  for r in "${runs[@]}"; do
    a=$base/validation_plateau/analysis/$(basename "$r")
    [ -e "$a" ] || { echo "collect.sh: no analysis $a (run the validation_plateau sweep to its end)" >&2; exit 1; }
    analyses+=("$a")
  done
  "$py" validation.plateau "${analyses[@]}" --csv "$docs/plateau.csv"
  "$py" plots.moments "${analyses[@]}" -o "$docs/plateau_moments.png" \
    --title "phi 0.635, D 1: moments of P(dx) at lag 0.1"
  pdfs=() ts=()
  for a in "${analyses[@]}"; do
    case "$a" in *_F0.02_s1.h5) pdfs+=("$a") ;; *_F0.036_s1.h5) ts+=("$a") ;; esac
  done
  [ ${#pdfs[@]} -gt 0 ] && "$py" plots.displacement_pdf "${pdfs[@]}" -o "$docs/plateau_pdf.png" \
    --title "phi 0.635, D 1: P(dx) at lag 0.1"
  [ ${#ts[@]} -gt 0 ] && "$py" plots.time_series "${ts[0]}" -o "$docs/plateau_time_series.png" \
    --title "phi 0.635, D 1, F_ex 0.036"
fi
transient_runs=()
runs_of validation_protocol && transient_runs+=("${runs[@]}")
runs_of validation_fig2 && transient_runs+=("${runs[@]}")
if [ ${#transient_runs[@]} -gt 0 ]; then
  "$py" validation.transients "$gd" "${transient_runs[@]}" --csv "$docs/transients.csv"
fi

# per_packing_tables NAME [OPTION...]: the drag table of `runs` as NAME and, with more than
# one packing (seed), one table per packing as NAME_sS, listed in `singles`.
per_packing_tables() {
  local name=$1 s r
  shift
  drag_table "$name" "$@"
  local all=("${runs[@]}")
  local seeds
  seeds=$(printf '%s\n' "${all[@]}" | sed -n 's/.*_s\([0-9]*\)\.h5$/\1/p' | sort -un)
  singles=()
  if [ "$(echo "$seeds" | wc -l)" -gt 1 ]; then
    for s in $seeds; do
      runs=()
      for r in "${all[@]}"; do case "$r" in *_s$s.h5) runs+=("$r") ;; esac; done
      drag_table "${name}_s$s" "$@"
      singles+=("${dest:-$docs}/${name}_s$s.csv")
    done
  fi
  runs=("${all[@]}")
}

# docs/validation/READINGS.md: the readings' drag runs (runs/sweeps/readings_*.yaml), over
# their packings and per packing, each with its figure.
for sweep in readings_plateau readings_plateau_compress readings_equal_distance readings_yield_bumpy \
             readings_yield_compress readings_collision_bumpy readings_linear_bumpy readings_zeta_bumpy \
             readings_collision_compress readings_linear_compress readings_zeta_compress; do
  runs_of $sweep || continue
  options=() plot=drag_law mixed=()
  case $sweep in
    readings_plateau) title="phi 0.635, D 1, bumpy wall"; options=(--log-law) ;;
    readings_plateau_compress) title="phi 0.635, D 1, compression protocol"; options=(--log-law) ;;
    readings_equal_distance) title="phi 0.62, D 1, default reading (its jamming point)"; options=(--log-law) ;;
    readings_yield_bumpy) title="phi 0.645 and 0.6487, D 5, bumpy wall" ;;
    readings_yield_compress) title="phi 0.645 and 0.6487, D 5, compression protocol" ;;
    readings_collision_bumpy) title="phi 0.55 and 0.60, D 1-5, bumpy wall" ;;
    readings_linear_bumpy) title="phi 0.62, D 1 and 5, bumpy wall" ;;
    readings_zeta_bumpy) title="zeta 0.1, 1, 10, phi 0.55 and 0.62, D 5, bumpy wall"; plot=zeta mixed=(--allow-mixed) ;;
    readings_collision_compress) title="phi 0.55 and 0.60, D 1-5, compression protocol" ;;
    readings_linear_compress) title="phi 0.62, D 1 and 5, compression protocol" ;;
    readings_zeta_compress) title="zeta 0.1, 1, 10, phi 0.55 and 0.62, D 5, compression protocol"; plot=zeta mixed=(--allow-mixed) ;;
  esac
  per_packing_tables $sweep "${mixed[@]}"
  "$py" plots.$plot "$docs/$sweep.csv" "$work/$sweep.h5" -o "$docs/$sweep.png" "${options[@]}" \
    --title "$title (packing's frame)"
done

# Issue 17's yield-force study (docs/yield/YIELD.md): per sweep the drag table over its
# packings and, with more than one, one table per packing (seed), whose brackets
# yield_force.py draws beside the ensemble's.
ydocs=${YIELD_DOCS:-$root/docs/yield}
mkdir -p "$ydocs"
for sweep in yield_friction yield_gravity; do
  runs_of $sweep || continue
  name=drag_${sweep}_$scale
  dest=$ydocs per_packing_tables "$name" --allow-mixed
  options=(--title "yield force, D 5 ($scale scale)")
  # Rows of one gravity do not name it (the sweep's figure gives it too).
  [ $sweep = yield_gravity ] && options+=(--gravity "[0.0, -0.001, 0.0]")
  [ ${#singles[@]} -gt 0 ] && options+=(--packings "${singles[@]}")
  "$py" plots.yield_force "$ydocs/$name.csv" -o "$ydocs/${sweep}_$scale.png" "${options[@]}"
done
if runs_of yield_drag; then
  dest=$ydocs drag_table drag_yield_drag --allow-mixed
  "$py" plots.drag_law "$ydocs/drag_yield_drag.csv" "$work/drag_yield_drag.h5" \
    -o "$ydocs/yield_drag.png" --title "phi 0.62, D 5: mu 0.3 beside mu 0 (packing's frame)"
fi
echo "collected into $docs and $ydocs"
