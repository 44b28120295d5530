#!/usr/bin/env bash
# cli_outputs.sh OUTDIR: runs each command of cli_outputs.txt (beside this script) with the
# helicalc on PATH, from an empty temporary folder, and saves its stdout, stderr and exit code
# in OUTDIR (NNN.cmd, NNN.out, NNN.err, NNN.rc). Two versions' outputs compared byte for byte:
#   PATH=/old/venv/bin:$PATH benchmarks/cli_outputs.sh /tmp/old
#   PATH=/new/venv/bin:$PATH benchmarks/cli_outputs.sh /tmp/new
#   diff -r /tmp/old /tmp/new
set -u
out=$1; mkdir -p "$out"; here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d); cd "$tmp" || exit 1
n=0
while IFS= read -r cmd; do
  [ -z "$cmd" ] && continue
  n=$((n+1)); f=$(printf '%s/%03d' "$out" $n)
  echo "$cmd" > "$f.cmd"
  NO_COLOR=1 COLUMNS=120 bash -c "$cmd" > "$f.out" 2> "$f.err" < /dev/null; echo $? > "$f.rc"
done < "$here/cli_outputs.txt"
rm -rf "$tmp"
echo "$n commands -> $out"
