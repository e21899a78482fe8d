#!/bin/sh
# check_install.sh BUILD TOP WORK: `cmake --install` of BUILD into WORK/prefix
# gives the executables, the manual page, the library, its headers, a
# CMake package and the Python package (which finds the program installed
# with it); the
# example program doc/examples/depth_study configures and builds against
# that package alone and solves the default scene at two depths.
set -e
build=$1 top=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in bin/dualcontact bin/dualcontact-solver include/dualcontact/app/run_scene.h \
         share/man/man1/dualcontact.1; do
  test -e "$work/prefix/$f" || { echo "not installed: $f"; exit 1; }
done
for f in libdualcontact.a cmake/dualcontact/dualcontactConfig.cmake; do
  ls "$work"/prefix/lib*/$f > /dev/null 2>&1 || { echo "not installed: $f"; exit 1; }
done
"$work/prefix/bin/dualcontact" --version
grep -q "Exit status" "$work/prefix/share/man/man1/dualcontact.1" || { echo "the manual page lacks --help"; exit 1; }
grep -q "Friction coefficient" "$work/prefix/share/man/man1/dualcontact.1" || { echo "the manual page lacks the entries"; exit 1; }
cmake -S "$top/doc/examples/depth_study" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/example" -j 2 > "$work/build.log"
cd "$work" && "$work/example/depth_study" --set "Output/Write VTU=false" "$top/prm/ball_halfspace.prm"
for d in depth_study_50 depth_study_100; do
  grep -q '"converged": true' "$work/$d/summary.json" || { echo "$d did not converge"; exit 1; }
done
# The Python package, found by PYTHONPATH alone, runs the installed program.
site="$work/prefix/lib/python3/dist-packages"
test -e "$site/dualcontact/__init__.py" || { echo "not installed: the Python package"; exit 1; }
env -u DUALCONTACT PYTHONPATH="$site" /usr/bin/python3 - "$work/prefix" "$top/prm/ball_halfspace.prm" "$work/python_sweep" <<'PYTHON'
import sys
import dualcontact
prefix, scene, output = sys.argv[1:4]
program = dualcontact.executable()
assert program.startswith(prefix), f"the package runs {program}, not the one installed with it"
curve = dualcontact.sweep(scene, "depth", [0.05, 0.1], {"Output/Write VTU": False}, output=output)
assert [p["depth"] for p in curve.sweep] == [0.05, 0.1] and curve.converged, curve.sweep
print(f"import dualcontact: {program} swept depths {[p['depth'] for p in curve.sweep]}")
PYTHON
rm -rf "$work/prefix" "$work/example" # a few hundred MB: kept only when something failed
echo "installed, a program of one's own built on it solved the scene twice, and Python swept it"
