#!/usr/bin/env bash
# The format check of CI: every C++ file git tracks must read as clang-format writes it (the style
# is .clang-format: Google's, 120 columns, includes left in their order).
#   scripts/check-format.sh          lists each file that differs and fails
#   scripts/check-format.sh --fix    rewrites them instead (make format)
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
if [ "${1:-}" = --fix ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
if ! clang-format --dry-run --Werror "${files[@]}" 2> /tmp/check-format.$$; then
  grep -o '^[^:]*:[0-9]*:[0-9]*: error' /tmp/check-format.$$ | cut -d: -f1 | sort -u | sed 's/^/check-format: not formatted: /' >&2
  rm -f /tmp/check-format.$$
  echo "check-format: run make format (clang-format -i with .clang-format) and commit the result" >&2
  exit 1
fi
rm -f /tmp/check-format.$$
echo "check-format: ${#files[@]} files formatted as .clang-format says"
