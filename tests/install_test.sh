#!/usr/bin/env bash
# The installed package as a user gets it: `cmake --install` into a temporary prefix; no
# installed file holds the path of the source or build tree; examples/ configured, built and
# run against the prefix alone; the installed `whipple validate` and `whipple simulate
# --animation` (its page template from share/whipple) run from another folder; a
# copy of the program without its data refused with a clear message; with a Python, the
# installed module imported from the prefix alone.
# Usage: install_test.sh <build dir> <source dir> <CMake generator> <C++ compiler>
#          [<Python> <module folder relative to the prefix>]
set -euo pipefail
build=$1 source=$2 generator=$3 compiler=$4 python=${5:-} python_dir=${6:-}

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
unset WHIPPLE_SHARE_DIR

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for layout in bin/whipple include/whipple/simulation/simulation.hpp lib/cmake/whipple/whipple-config.cmake \
              share/whipple/plot_figures.py share/whipple/viewer.html share/whipple/data/reference \
              share/whipple/data/bicycles; do
  [ -e "$prefix/$layout" ] || { echo "install_test: $layout is not installed" >&2; exit 1; }
done
if found=$(grep -rlF -e "$source" -e "$build" "$prefix"); then
  echo "install_test: installed files hold the source or build path:" >&2
  echo "$found" >&2
  exit 1
fi
echo "no installed file holds '$source' or '$build'"

if [ -n "$python" ]; then
  # Where the module goes is on the path of Debian's Python for the prefixes /usr and /usr/local.
  for system_prefix in /usr /usr/local; do
    "$python" -c "import sys; assert '$system_prefix/$python_dir' in sys.path, sys.path" ||
      { echo "install_test: $system_prefix/$python_dir is not on the path of $python" >&2; exit 1; }
  done
  (cd "$work" && PYTHONPATH="$prefix/$python_dir" "$python" -c '
import whipple
assert whipple.__file__.startswith("'"$prefix"'"), whipple.__file__
speeds = whipple.critical_speeds(whipple.Bicycle("benchmark"))
print("installed Python module: v_w = %.4f m/s, v_c = %.4f m/s from %s" % (speeds["v_w"], speeds["v_c"], whipple.__file__[len("'"$prefix"'") + 1:]))
')
fi

cmake -S "$source/examples" -B "$work/example" -G "$generator" -DCMAKE_CXX_COMPILER="$compiler" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >"$work/example-configure.log"
cmake --build "$work/example" >"$work/example-build.log" || { cat "$work/example-build.log" >&2; exit 1; }
"$work/example/benchmark_bicycle"

mkdir "$work/elsewhere"
cd "$work/elsewhere"
"$prefix/bin/whipple" validate --output report 2>"$work/validate.log" | tail -n 3
[ -s report/report.md ] && [ -s report/report.json ] || { echo "install_test: no report written" >&2; exit 1; }
echo "installed whipple validate: every check passed, report written in another folder"
"$prefix/bin/whipple" simulate --duration 0.5 --animation page.html >/dev/null
grep -q 'id="whipple-run"' page.html || { echo "install_test: the installed whipple wrote no animation page" >&2; exit 1; }
echo "installed whipple simulate --animation: the page written in another folder"

# A copy of the program away from its share/whipple is refused with a message naming the
# variable that points it to the data (exit status 2, bad input), not a crash.
mkdir "$work/copy"
cp "$prefix/bin/whipple" "$work/copy/"
status=0
"$work/copy/whipple" validate --output report 2>"$work/copy.err" >/dev/null || status=$?
[ "$status" -eq 2 ] && grep -q WHIPPLE_SHARE_DIR "$work/copy.err" ||
  { echo "install_test: a copied whipple without data: status $status, $(cat "$work/copy.err")" >&2; exit 1; }
echo "a copied whipple without its data: $(cat "$work/copy.err")"
