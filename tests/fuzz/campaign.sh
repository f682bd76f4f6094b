#!/usr/bin/env bash
# An exploratory fuzz campaign -- not part of CI (CI runs tests/fuzz/run_fuzzers.sh, which
# is deterministic). Random seed, libFuzzer's fork mode, as long as you like. Run it before
# you stop and commit what it finds:
#   - each crash / internal error / timeout reproducer (BUILD_DIR/fuzz-campaign/NAME-*) as a
#     corpus file tests/fuzz/corpus/NAME/<finding-name>, plus a regression test named after
#     the bug (tests/bad_input/corpus.json or a unit test);
#   - optionally the new coverage it reached (BUILD_DIR/fuzz-campaign/NAME-new/, already
#     minimised against the committed corpus) into tests/fuzz/corpus/NAME/.
#   tests/fuzz/campaign.sh BUILD_DIR [SECONDS_PER_TARGET] [SEED]
set -uo pipefail
build=$1
seconds=${2:-600}
seed=${3:-$RANDOM$RANDOM}
here=$(cd "$(dirname "$0")" && pwd)
out="$build/fuzz-campaign"
mkdir -p "$out"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
echo "campaign: seed $seed, ${seconds}s per target, results in $out"
for target in fuzz_parser fuzz_commands; do
  name=${target#fuzz_}
  bin="$build/tests/fuzz/$target"
  work="$out/$name-work"
  mkdir -p "$work" "$out/$name-new"
  cp -n "$here/corpus/$name"/* "$work"/
  echo "campaign: $target"
  "$bin" "$work" -seed="$seed" -fork=2 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$seconds" -timeout=30 -rss_limit_mb=3072 -max_len=512 \
    -artifact_prefix="$out/$name-" > "$out/$name.log" 2>&1
  grep -E "^#[0-9]+: *cov:" "$out/$name.log" | tail -n 1
  # what the run reached beyond the committed corpus, minimised: merge into a copy of the
  # committed corpus, keep the files that were added
  merged=$(mktemp -d)
  cp "$here/corpus/$name"/* "$merged"/
  "$bin" -merge=1 -timeout=30 -rss_limit_mb=3072 "$merged" "$work" > "$out/$name-merge.log" 2>&1
  for f in "$merged"/*; do
    [ -e "$here/corpus/$name/$(basename "$f")" ] || mv "$f" "$out/$name-new/"
  done
  rm -rf "$merged"
  echo "campaign: $target: $(ls "$out/$name-new" | wc -l) new corpus input(s) in $out/$name-new"
  ls "$out/$name"-crash-* "$out/$name"-timeout-* "$out/$name"-oom-* "$out/$name"-leak-* 2>/dev/null |
    sed "s|^|campaign: finding: |"
done
