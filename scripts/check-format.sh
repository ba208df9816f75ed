#!/usr/bin/env bash
# Checks, without changing anything, that the C++ sources (*.h, *.cc) follow .clang-format.
# Files are those git knows or would add (git ls-files: tracked plus untracked, not ignored),
# so build folders are skipped; folders that do not exist are skipped.
# CLANG_FORMAT names the binary (default clang-format; CI uses Debian 12's clang-format 14).
# Exits 1 if a file needs formatting: `clang-format -i FILE` fixes it.
set -euo pipefail
cd "$(dirname "$0")/.."

clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null; then
  echo "check-format: '$clang_format' not found (Debian: apt-get install clang-format)" >&2
  exit 2
fi

folders=()
for folder in frontend mapping backend pipeline search eval apps tests; do
  [[ -d "$folder" ]] && folders+=("$folder")
done
[[ ${#folders[@]} -gt 0 ]] || { echo "check-format: no source folders" >&2; exit 2; }

files=()
while IFS= read -r -d '' file; do
  [[ "$file" == *.h || "$file" == *.cc ]] || continue
  [[ -f "$file" ]] || continue  # deleted in the working tree
  files+=("$file")
done < <(git ls-files -z --cached --others --exclude-standard -- "${folders[@]}")

if [[ ${#files[@]} -eq 0 ]]; then
  echo "check-format: no *.h / *.cc files" >&2
  exit 0
fi

if printf '%s\0' "${files[@]}" | xargs -0 "$clang_format" --dry-run --Werror; then
  exit 0
fi
echo "check-format: some of the ${#files[@]} files need formatting ($("$clang_format" --version));" \
  "fix with: clang-format -i FILE" >&2
exit 1
