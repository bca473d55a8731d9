#!/usr/bin/env bash
# Checks that the C++ sources follow the repository's .clang-format (clang-format --dry-run --Werror):
#   scripts/check-format.sh          every .cpp and .h under lib/ demos/ tool/ tests/ bench/
#   scripts/check-format.sh BASE     only those changed since the git revision BASE (e.g. main)
# Exits non-zero, naming each file and line, if any needs formatting; clang-format -i FILE fixes it.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
source "$ROOT/scripts/install-missing.sh"
install_missing clang-format
cd "$ROOT"

FOLDERS=(lib demos tool tests bench)
# The book's code as printed is left as the book sets it out.
AS_PRINTED='^tool/templates/'  # the book's code as printed, and templates with @PLACEHOLDERS@

if (($#)); then
  # From where this branch left BASE, so that what BASE changed since is not counted as ours.
  mapfile -t files < <(git diff --name-only --diff-filter=ACMR "$(git merge-base "$1" HEAD)" -- "${FOLDERS[@]}")
else
  mapfile -t files < <(git ls-files -- "${FOLDERS[@]}")
fi
sources=()
for f in "${files[@]}"; do
  [[ "$f" =~ \.(cpp|h)$ && ! "$f" =~ $AS_PRINTED && -f "$f" ]] && sources+=("$f")
done
((${#sources[@]})) || { echo "check-format: no C++ files to check"; exit 0; }
if clang-format --dry-run --Werror "${sources[@]}"; then
  echo "check-format: ${#sources[@]} files follow .clang-format"
else
  echo "check-format: reformat the files above with clang-format -i" >&2
  exit 1
fi
