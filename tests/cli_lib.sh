# tests/cli_lib.sh, sourced by the command-line tests: their shared set-up and helpers.
#
#   cli_setup BIN CONFIG   sets bin and config (absolute), makes a temporary folder the
#                          working directory ($work) and removes it at exit
#   fail MESSAGE           prints FAIL: MESSAGE and exits 1
#   field RUN KEY          a field of `granudrag analyze RUN --json` (strings unquoted)
#   steps_of RUN           the steps the run file's last checkpoint holds (0 if unreadable)
#   wait_progress RUN STEP PID
#                          waits until RUN holds a checkpoint beyond STEP; returns 1 if
#                          process PID ends first (or after 120 s)
#   signal_mid_run RUN STEP PID SIGNAL
#                          waits as wait_progress, then freezes PID (SIGSTOP), sends it
#                          SIGNAL and wakes it (SIGCONT): the signal lands mid-run on any
#                          machine, however fast, once the run outlasts one poll (~50 ms);
#                          returns 1 if PID ended first

cli_setup() {
  bin=$(realpath "$1") config=$(realpath "$2")
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cd "$work"
}

fail() {
  echo "FAIL: $*"
  exit 1
}

field() { "$bin" analyze "$1" --json | sed -n "s/^  \"$2\": \"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}$/\1/p"; }

steps_of() {
  local s
  s=$(field "$1" steps 2> /dev/null) || true
  echo "${s:-0}"
}

wait_progress() {
  for _ in $(seq 1 6000); do
    [ -f "$1" ] && [ "$(steps_of "$1")" -gt "$2" ] && return 0
    kill -0 "$3" 2> /dev/null || return 1
    sleep 0.02
  done
  return 1
}

signal_mid_run() {
  wait_progress "$1" "$2" "$3" || return 1
  kill -STOP "$3" 2> /dev/null || return 1
  kill "-$4" "$3"
  kill -CONT "$3" 2> /dev/null || true
}
