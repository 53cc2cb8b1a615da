#!/usr/bin/env bash
# scripts/format.sh [--check]: formats every tracked C++ file with the repository's
# .clang-format and clang-format 14 (Debian 12's; other versions break lines differently).
# --check (what CI runs): changes nothing, lists every file that is not formatted, exits 1.
set -euo pipefail
cd "$(dirname "$0")/.."
tool=$(command -v clang-format-14 || true)
if [ -z "$tool" ]; then
  echo "format.sh: clang-format-14 is not installed (bash scripts/deps.sh --tests installs it)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = --check ]; then
  said=$(mktemp)
  trap 'rm -f "$said"' EXIT
  if ! "$tool" --dry-run -Werror "${files[@]}" 2>"$said"; then
    grep -o '^[^:]*:[0-9]*:[0-9]*: error' "$said" | cut -d: -f1 | sort -u |
      sed 's/^/not formatted: /' >&2
    echo "format.sh: run bash scripts/format.sh to format them" >&2
    exit 1
  fi
  echo "format.sh: ${#files[@]} files formatted as .clang-format says"
else
  "$tool" -i "${files[@]}"
fi
