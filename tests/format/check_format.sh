#!/usr/bin/env bash
# Fails, listing the files, when a C++ source of the project breaks .clang-format.
# Usage: check_format.sh SOURCE_DIR
set -euo pipefail
cd "$1"
mapfile -d '' files < <(find core samplers processing collision environments tests tools python examples \
  \( -name '*.cpp' -o -name '*.h' \) -print0 | sort -z)
if ! out=$(clang-format --dry-run -Werror "${files[@]}" 2>&1); then
  echo "$out" | grep -E '^[^ ]+:[0-9]+:[0-9]+: (error|warning)' | cut -d: -f1 | sort | uniq -c
  echo "clang-format: the files above break .clang-format (run clang-format -i on them)"
  exit 1
fi
echo "clang-format: ${#files[@]} files clean"
