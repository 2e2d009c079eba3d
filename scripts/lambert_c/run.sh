#!/bin/sh
# Lambert's formula in plain C beside radcol's lambert and analytic routes, model 1, one
# thread, n = 1024 and 4096, in one run (docs/performance.md). Usage, from the repository:
#   scripts/lambert_c/run.sh [path/to/radcol]     (default target/release/radcol)
# Prints one JSON line per (route, n) and the load average before and after.
set -e
here=$(dirname "$0")
radcol=${1:-target/release/radcol}
bin=${TMPDIR:-/tmp}/radcol-lambert-c.$$
cc -O3 -o "$bin" "$here/lambert.c" -lm
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for n in 1024 4096; do
    "$bin" $n 5
    "$radcol" assemble --model 1 --n $n --method lambert --threads 1 --repeat 5 --json
    "$radcol" assemble --model 1 --n $n --method analytic --threads 1 --repeat 5 --json
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
rm -f "$bin"
