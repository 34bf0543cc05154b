#!/usr/bin/env bash
# Soak test: `granudrag run` for a few minutes at 2 threads with frequent checkpoints
# and snapshots, sampling its resident memory and open file descriptors every 5 s.
# Fails if memory grows by more than 5% (plus 2 MB) from the first minute to the end,
# or if the descriptor count grows. Usage: bench/soak.sh [BIN] [SECONDS]
set -euo pipefail
bin=$(realpath "${1:-build/release/granudrag}") secs=${2:-180}
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'kill "$pid" 2> /dev/null || true; rm -rf "$work"' EXIT
cd "$work"
OMP_NUM_THREADS=2 "$bin" run "$root/tests/data/small_run.toml" -o soak.h5 \
  --set run.steps=100000000 --set output.checkpoint_every=2000 --set output.snapshot_every=1000 \
  > run.log 2>&1 &
pid=$!
sleep 5
echo "  t/s   RSS/kB  fds  file/kB"
t=0 first=0 fds0=0 worst=0 fds=0
while [ "$t" -lt "$secs" ] && kill -0 "$pid" 2> /dev/null; do
  rss=$(awk '/VmRSS/ {print $2}' /proc/$pid/status)
  fds=$(ls /proc/$pid/fd | wc -l)
  size=$(( $(stat -c %s soak.h5 2> /dev/null || echo 0) / 1024 ))
  printf "%5d %8d %4d %8d\n" "$t" "$rss" "$fds" "$size"
  [ "$t" -le 60 ] && [ "$rss" -gt "$first" ] && first=$rss
  [ "$t" -eq 0 ] && fds0=$fds
  [ "$rss" -gt "$worst" ] && worst=$rss
  sleep 5
  t=$((t + 5))
done
kill -0 "$pid" 2> /dev/null || { echo "FAIL: the run ended early"; cat run.log; exit 1; }
echo "largest RSS in the first minute ${first} kB, over the whole run ${worst} kB; fds ${fds0} -> ${fds}"
[ "$worst" -le $(( first * 105 / 100 + 2048 )) ] || { echo "FAIL: memory grows"; exit 1; }
[ "$fds" -le "$fds0" ] || { echo "FAIL: file descriptors leak"; exit 1; }
echo PASS
