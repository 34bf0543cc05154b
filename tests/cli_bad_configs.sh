#!/usr/bin/env bash
# Every file in tests/data/bad_configs, given to each subcommand that reads a config
# (`config`, `pack`, `run`): exit code 2, nothing on stdout, one error line that names
# the file, and no output file written. Usage: cli_bad_configs.sh BIN DIR
set -u
bin=$1 dir=$2 failed=0 n=0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for f in "$dir"/*.toml; do
  for cmd in config pack run; do
    n=$((n + 1))
    args=("$cmd" "$f")
    [ "$cmd" != config ] && args+=(-o "$work/out.h5")
    out=$("$bin" "${args[@]}" 2>"$work/err"); rc=$?
    err=$(cat "$work/err")
    if [ "$rc" -ne 2 ] || [ -n "$out" ] || ! grep -q -- "$f" <<<"$err" ||
       [ "$(wc -l <<<"$err")" -ne 1 ] || [ -e "$work/out.h5" ]; then
      echo "FAIL $cmd $f: exit $rc, stdout: $out, stderr: $err"; failed=$((failed + 1))
    fi
    rm -f "$work/out.h5"
  done
done
echo "$((n - failed)) passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$n" -gt 0 ]
