#!/usr/bin/env bash
# Runs deckwake's libFuzzer targets (tests/fuzz/) from their seed corpora.
#
#   tests/fuzz/run_fuzzers.sh BUILD_DIR (--seconds N | --runs N) [--jobs J] [--only NAME] [--keep DIR]
#
# BUILD_DIR is a build configured with -DDECKWAKE_SANITIZE=address -DDECKWAKE_BUILD_FUZZERS=ON; run it
# under .ci/sanitizers/with-options address for the project's sanitizer options. --seconds bounds
# each target's time (CI: 30), --runs its executions (the README's 10^6 figures). J targets run at
# once (default 1). New inputs go to a scratch corpus (under --keep DIR, or a temporary folder),
# never into the checked-in seeds; a crash, leak, timeout or sanitizer report is kept there as
# crash-*, leak-*, timeout-*, with the target's log. Prints one line per target (executions, time,
# rate, corpus units), then "fuzz: P passed, F failed"; exits 1 if any target failed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
usage() { echo "usage: $0 BUILD_DIR (--seconds N | --runs N) [--jobs J] [--only NAME] [--keep DIR]" >&2; exit 2; }
[ $# -ge 3 ] || usage
build="$(cd "$1" && pwd)"
shift
seconds=0 runs=-1 jobs=1 only="" keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2 ;;
    --runs) runs=$2 ;;
    --jobs) jobs=$2 ;;
    --only) only=$2 ;;
    --keep) keep=$2 ;;
    *) usage ;;
  esac
  shift 2
done
[ "$seconds" != 0 ] || [ "$runs" != -1 ] || usage
if [ -n "$keep" ]; then mkdir -p "$keep"; work="$(cd "$keep" && pwd)"; else work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT; fi

targets=()
for seeds in "$here"/corpus/*/; do
  name="$(basename "$seeds")"
  [ -z "$only" ] || [ "$name" = "$only" ] || continue
  [ -x "$build/tests/fuzz/${name}_fuzzer" ] || { echo "run_fuzzers: $build/tests/fuzz/${name}_fuzzer is not built" >&2; exit 2; }
  targets+=("$name")
done
[ ${#targets[@]} -gt 0 ] || { echo "run_fuzzers: no target named '$only' (tests/fuzz/corpus/)" >&2; exit 2; }

run_one() {  # run_one NAME: one target; its log and findings under $work/NAME
  local name=$1 out="$work/$1"
  mkdir -p "$out/corpus"
  local limit=()
  [ "$seconds" = 0 ] || limit+=(-max_total_time="$seconds")
  [ "$runs" = -1 ] || limit+=(-runs="$runs")
  if "$build/tests/fuzz/${name}_fuzzer" "${limit[@]}" -timeout=25 -rss_limit_mb=3072 -print_final_stats=1 \
       -artifact_prefix="$out/" "$out/corpus" "$here/corpus/$name" > "$out/log" 2>&1; then
    echo passed > "$out/result"
  else
    echo failed > "$out/result"
  fi
}
export -f run_one
export work build seconds runs here
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'

passed=0 failed=0
printf '%-22s %12s %9s %10s %7s  %s\n' target executions seconds "exec/s" units result
for name in "${targets[@]}"; do
  out="$work/$name"
  result="$(cat "$out/result")"
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log" | tail -1)"
  time_s="$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$out/log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/log" | tail -1)"
  units="$(find "$out/corpus" -type f | wc -l)"
  printf '%-22s %12s %9s %10s %7s  %s\n' "$name" "${executions:-?}" "${time_s:-?}" "${rate:-?}" "$units" "$result"
  if [ "$result" = passed ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "--- $name: the end of its log ($out/log):"
    tail -40 "$out/log"
  fi
done
echo "fuzz: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
