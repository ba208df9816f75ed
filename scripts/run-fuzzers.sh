#!/usr/bin/env bash
# Runs every libFuzzer target of a CONTEXTSLAM_FUZZ build for a bounded time each, on a copy of
# its seed corpus (the repository's corpus is not written to). An input that crashes a target is
# left as crash-* in the work folder and fails the run: add it to tests/fuzz/corpus/<target>/ as a
# regression test once fixed.
#
# Usage: scripts/run-fuzzers.sh BUILD_DIR [SECONDS_PER_TARGET [TARGET...]]   (default 60 s, every
# target)
set -euo pipefail
build="$(cd "${1:?usage: $0 BUILD_DIR [SECONDS_PER_TARGET]}" && pwd)"
seconds="${2:-60}"
targets=("${@:3}")
root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d)"
status=0
for corpus in "$root"/tests/fuzz/corpus/*/; do
  target=$(basename "$corpus")
  if [[ ${#targets[@]} -gt 0 && ! " ${targets[*]} " =~ " $target " ]]; then continue; fi
  binary="$build/bin/$target"
  [[ -x "$binary" ]] || { echo "run-fuzzers: $binary is missing (configure with -DCONTEXTSLAM_FUZZ=ON)" >&2; exit 2; }
  mkdir -p "$work/$target"
  cp "$corpus"/* "$work/$target/"
  echo "run-fuzzers: $target for ${seconds} s" >&2
  if ! (cd "$work" && "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 "$work/$target" 2>"$work/$target.log"); then
    echo "run-fuzzers: $target failed; its inputs and log are in $work" >&2
    tail -40 "$work/$target.log" >&2
    status=1
  fi
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|cov: " "$work/$target.log" | tail -3 >&2 || true
done
[[ $status -eq 0 ]] && rm -rf "$work"
exit $status
