#!/usr/bin/env bash
# CI's fuzz stage, deterministic: it judges the submitted code, not the luck of a run.
# For each target:
#   1. replay every input of the committed corpus (tests/fuzz/corpus/NAME: the seeds and
#      every past finding) once;
#   2. a fixed-seed mutation run of RUNS executions (-seed=1, one process, no fork mode),
#      so two runs of the same code try the same inputs.
# Fails (exit 1) on any finding: a crash, a sanitizer report, an internal error or an input
# slower than the per-input limit; the reproducer is left in BUILD_DIR/fuzz-findings/.
# Exploratory campaigns (random seeds, long runs, fork mode) are tests/fuzz/campaign.sh.
#   tests/fuzz/run_fuzzers.sh BUILD_DIR [RUNS]
set -uo pipefail
build=$1
runs=${2:-${SDOMAIN_FUZZ_RUNS:-4000}}
here=$(cd "$(dirname "$0")" && pwd)
findings="$build/fuzz-findings"
mkdir -p "$findings"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
# The same options for both steps: the per-input limit is far above the commands' own
# deadline (fuzz_commands gives each input --timeout 5), so only a real hang reaches it.
common=(-timeout=120 -rss_limit_mb=3072 -max_len=512 -print_final_stats=1)
# GiNaC seeds its hashes (and so the order of terms it keeps) with the addresses of type
# names: with address-space randomisation every run would order expressions differently,
# reach different code and mutate differently. Without it the run is reproducible.
norand=()
if setarch "$(uname -m)" -R true 2>/dev/null; then norand=(setarch "$(uname -m)" -R); fi
status=0
for target in fuzz_parser fuzz_commands; do
  name=${target#fuzz_}
  bin="$build/tests/fuzz/$target"
  rm -f "$findings/$name"-* # this run's findings only
  echo "fuzz: $target: replaying the committed corpus ($(ls "$here/corpus/$name" | wc -l) inputs)"
  if ! "${norand[@]}" "$bin" "${common[@]}" -runs=0 -artifact_prefix="$findings/$name-replay-" \
        "$here/corpus/$name" > "$findings/$name-replay.log" 2>&1; then
    echo "fuzz: $target: a committed corpus input fails:"
    tail -n 40 "$findings/$name-replay.log"
    status=1
    continue
  fi
  work=$(mktemp -d)
  cp "$here/corpus/$name"/* "$work"/
  echo "fuzz: $target: $runs mutations, seed 1"
  if ! "${norand[@]}" "$bin" "${common[@]}" -seed=1 -runs="$runs" -reload=0 -artifact_prefix="$findings/$name-" \
        "$work" > "$findings/$name.log" 2>&1; then
    echo "fuzz: $target found a problem:"
    tail -n 40 "$findings/$name.log"
    status=1
  else
    grep -E "^#[0-9]+: *(cov|DONE)" "$findings/$name.log" | tail -n 1
  fi
  rm -rf "$work"
done
exit $status
