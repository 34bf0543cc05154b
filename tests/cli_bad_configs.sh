#!/usr/bin/env bash
# Every file in tests/data/bad_configs: `granudrag config` exits with 2, writes nothing to
# stdout, and prints one error line that names the file. Usage: cli_bad_configs.sh BIN DIR
set -u
bin=$1 dir=$2 failed=0 n=0
for f in "$dir"/*.toml; do
  n=$((n + 1))
  out=$("$bin" config "$f" 2>/tmp/granudrag_err.$$); rc=$?
  err=$(cat /tmp/granudrag_err.$$)
  if [ "$rc" -ne 2 ] || [ -n "$out" ] || ! grep -q -- "$f" <<<"$err" || [ "$(wc -l <<<"$err")" -ne 1 ]; then
    echo "FAIL $f: exit $rc, stderr: $err"; failed=$((failed + 1))
  fi
done
rm -f /tmp/granudrag_err.$$
echo "$((n - failed)) passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$n" -gt 0 ]
