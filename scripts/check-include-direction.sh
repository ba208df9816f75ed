#!/usr/bin/env bash
# Checks the layering of the libraries: frontend <- mapping <- backend <- pipeline <- search <- eval <- apps.
# A folder may include ("X/...") only from itself and the folders to its left; apps may include all.
# tests/ are exempt. Folders absent from ROOT are skipped.
#
# Usage: scripts/check-include-direction.sh [ROOT]   (ROOT defaults to .)
# Prints "file:line: FOLDER may not include from X" for each violation (file relative to ROOT);
# exits 1 if there is any, 0 otherwise, 2 on a usage error.
set -euo pipefail

layers=(frontend mapping backend pipeline search eval apps)

root="${1:-.}"
if [[ $# -gt 1 || ! -d "$root" ]]; then
  echo "usage: $0 [ROOT]  (ROOT: a contextslam source tree)" >&2
  exit 2
fi
cd "$root"

# rank[folder] = position in the layering.
declare -A rank
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done

include_re='^[[:space:]]*#[[:space:]]*include[[:space:]]*"([^/"]+)/'
violations=0
for folder in "${layers[@]}"; do
  [[ -d "$folder" ]] || continue
  own=${rank[$folder]}
  while IFS= read -r -d '' file; do
    line_number=0
    while IFS= read -r line || [[ -n "$line" ]]; do
      line_number=$((line_number + 1))
      [[ "$line" =~ $include_re ]] || continue
      target=${BASH_REMATCH[1]}
      [[ -n "${rank[$target]+set}" ]] || continue  # not a layered folder (system, tests/, ...)
      if ((rank[$target] > own)); then
        echo "$file:$line_number: $folder may not include from $target"
        violations=$((violations + 1))
      fi
    done <"$file"
  done < <(find "$folder" -type f \( -name '*.h' -o -name '*.cc' \) -print0 | sort -z)
done

if ((violations > 0)); then
  echo "check-include-direction: $violations violation(s) of frontend <- mapping <- backend <- pipeline <- search <- eval <- apps" >&2
  exit 1
fi
exit 0
