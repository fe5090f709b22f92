#!/usr/bin/env bash
# Every single-crossing example (examples/*.ini without a [study] or [ensemble] section) runs
# from the repository root as its header says, and from any other working directory (a file it
# names is taken from its own folder), and writes its history; the study examples are run by
# scripts/demo. Usage: tests/app/run_examples.sh path/to/vbi
set -euo pipefail
vbi=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$root"
n=0
for example in examples/*.ini; do
  if grep -qE '^\[(study|ensemble)' "$example"; then continue; fi
  name=$(basename "$example" .ini)
  "$vbi" run --config "$example" --out "$work/$name" > "$work/$name.log"
  test -s "$work/$name/history.csv"
  test -s "$work/$name/run.json"
  # From elsewhere: the same history.
  (cd "$work" && "$vbi" run --config "$root/$example" --out "$work/$name.elsewhere" \
     > "$work/$name.elsewhere.log")
  cmp "$work/$name/history.csv" "$work/$name.elsewhere/history.csv"
  echo "ok: $example ($(($(wc -l < "$work/$name/history.csv") - 1)) rows)"
  n=$((n + 1))
done
(( n > 0 ))
echo "$n examples ran"
