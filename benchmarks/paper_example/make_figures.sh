#!/bin/sh
# Run the paper's example 1 under both non-penetration conditions and draw
# the analogues of its Figs. 1-4 into benchmarks/paper_example/.
#   benchmarks/paper_example/make_figures.sh [BUILD_DIR]
set -e
top=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$top/build}
out=$(mktemp -d)
"$build/dualcontact" --output "$out/normal" "$top/prm/ball_halfspace.prm"
"$build/dualcontact" --output "$out/linearized" "$top/prm/ball_halfspace_linearized.prm"
/usr/bin/python3 "$top/benchmarks/paper_example/plot_figures.py" "$out/normal" "$out/linearized" --to "$top/benchmarks/paper_example"
rm -rf "$out"
