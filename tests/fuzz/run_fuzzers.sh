#!/usr/bin/env bash
# Run every fuzz target for SECONDS each, starting from the committed seed corpus.
# Fails (exit 1) on any finding: a crash, a sanitizer report or an internal error; the
# reproducer is left in BUILD_DIR/fuzz-findings/. Fuzzing runs in libFuzzer's fork mode:
# an input that is merely slow or large (a valid problem GiNaC needs long for) is listed,
# not failed -- the CLI ends such runs with its time limit and memory cap (exit 3).
#   tests/fuzz/run_fuzzers.sh BUILD_DIR [SECONDS]
set -uo pipefail
build=$1
seconds=${2:-60}
here=$(cd "$(dirname "$0")" && pwd)
findings="$build/fuzz-findings"
mkdir -p "$findings"
status=0
for target in fuzz_parser fuzz_commands; do
  name=${target#fuzz_}
  rm -f "$findings/$name"-* # this run's findings only
  work=$(mktemp -d)
  cp "$here/corpus/$name"/* "$work"/ 2>/dev/null || true
  echo "fuzz: $target for ${seconds}s"
  if ! LSAN_OPTIONS=suppressions=$here/lsan.supp "$build/tests/fuzz/$target" "$work" -fork=1 -ignore_timeouts=1 -ignore_ooms=1 \
        -max_total_time="$seconds" -timeout=20 \
        -rss_limit_mb=3072 -max_len=512 -artifact_prefix="$findings/$name-" \
        -print_final_stats=1 > "$findings/$name.log" 2>&1; then
    echo "fuzz: $target found a problem:"
    tail -n 40 "$findings/$name.log"
    status=1
  else
    grep -E "^#[0-9]+: *cov:" "$findings/$name.log" | tail -n 1
    slow=$(ls "$findings"/"$name"-timeout-* "$findings"/"$name"-oom-* 2>/dev/null | wc -l)
    [ "$slow" -gt 0 ] && echo "fuzz: $target: $slow slow or large input(s), ended by the limits (listed in $findings)"
  fi
  rm -rf "$work"
done
exit $status
