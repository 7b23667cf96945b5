#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# cmake --install into a temporary prefix, then from there: the layout (lp,
# liblp with its SONAME, the header, pkg-config and CMake files, the Python
# package, the data, the man page and the completion), the installed lp
# moved to another prefix and run from another folder with the source and
# build trees out of its reach (lp paper, validate, keys, a fit of the
# installed reference table), the C example (docs/library.md) built with pkg-config
# and with find_package, its numbers against the installed lp, and the
# pytest suite on the installed package (LP_PYTEST_QUICK=1: without the long
# runs).
#   install_case.sh BUILD_DIR SOURCE_DIR PYTHON PYTHON_DIR
set -eu
build=$1 src=$2 python=$3 pydir=$4
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
prefix=$dir/prefix
cmake --install "$build" --prefix "$prefix" > "$dir/install.log"
fail() { echo "FAIL $*"; exit 1; }
pc=$(find "$prefix" -name looping-pendulum.pc)
[ -n "$pc" ] || fail "no looping-pendulum.pc under the prefix"
export PKG_CONFIG_PATH=$(dirname "$pc")
libdir=$(pkg-config --variable=libdir looping-pendulum)
[ -x "$prefix/bin/lp" ] && [ -f "$prefix/include/lp/lp.h" ] && [ -f "$libdir/liblp.so.1" ] \
  || fail "layout: $(cd "$prefix" && find . -type f | sort | tr '\n' ' ')"
soname=$(objdump -p "$libdir/liblp.so.1" | awk '/SONAME/ {print $2}')
[ "$soname" = liblp.so.1 ] || fail "SONAME $soname"
echo "ok   installed lp, liblp ($soname), lp.h, looping-pendulum.pc, CMake config, Python package"
loaded() { readlink -f "$(ldd "$1" | awk '/liblp.so.1 =>/ {print $3}')"; }
data=$prefix/share/looping-pendulum
for f in scenarios/script.ini scenarios/experiment.ini reference/paper_table.csv \
         examples/fit_tracker.txt bench/bench_scipy.py; do
  [ -f "$data/$f" ] || fail "no $f under share/looping-pendulum"
done
[ -f "$prefix/share/man/man1/lp.1" ] || fail "no man page share/man/man1/lp.1"
[ -f "$prefix/share/bash-completion/completions/lp" ] || fail "no bash completion"
echo "ok   data, man page and bash completion installed"
# lp is the command line over the modules, not a client of liblp.
ldd "$prefix/bin/lp" | grep -q liblp && fail "the installed lp links liblp: $(ldd "$prefix/bin/lp" | grep liblp)"
# Nothing in the program or library names the trees it was built from.
for f in "$prefix/bin/lp" "$libdir/liblp.so.1"; do
  if strings "$f" | grep -F -e "$src" -e "$(cd "$build" && pwd)" > "$dir/paths.txt"; then
    fail "$f names the build's trees: $(head -3 "$dir/paths.txt")"
  fi
done
echo "ok   lp and liblp name neither the source nor the build tree"

# The prefix moved elsewhere, run from an empty folder. As root, in a mount
# namespace whose source tree is an empty tmpfs, so that nothing of the
# clone is in reach.
moved=$dir/moved
cp -a "$prefix" "$moved"
mkdir "$dir/elsewhere"
hide() { "$@"; }
if [ "$(id -u)" = 0 ] && unshare -m true 2> /dev/null; then
  hide() { unshare -m sh -c 'mount -t tmpfs tmpfs "$0" && exec "$@"' "$src" "$@"; }
  echo "ok   (the source tree hidden under a tmpfs for the moved lp's runs)"
fi
(
  cd "$dir/elsewhere"
  hide "$moved/bin/lp" keys > keys.txt || fail "moved lp keys"
  grep -q '^\[rod\]' keys.txt || fail "lp keys printed no [rod] section"
  hide "$moved/bin/lp" paper --no-multibody --out-dir paper > paper.txt 2>&1 || fail "moved lp paper: $(tail -3 paper.txt)"
  [ -s paper/paper_table.md ] || fail "lp paper wrote no table"
  hide "$moved/bin/lp" validate --set multibody.segments=150 --set run.t_end=0.15 --out-dir v > v.txt 2>&1 \
    || fail "moved lp validate: $(tail -3 v.txt)"
  [ -s v/validation.png ] && [ -s v/report.json ] || fail "lp validate wrote no plot or report"
  hide "$moved/bin/lp" fit --data "$moved/share/looping-pendulum/reference/paper_table.csv" \
    --free rod.mu=0.05:0.6 --quiet --json fit.json > fit.txt 2>&1 || fail "moved lp fit: $(tail -3 fit.txt)"
  "$python" - <<'PY' || fail "the moved lp's fit of the installed table"
import json
r = json.load(open("fit.json"))
mu = r["parameters"][0]
# The report's table holds 24 trials (4 mass ratios x 6): 23 dof with mu free.
assert r["converged"] and r["dof"] == 23 and 0.05 < mu["value"] < 0.6, (r["dof"], mu)
print("ok   the moved lp (from another folder): keys, paper, validate, fit of the installed table (24 trials, mu %.4f)" % mu["value"])
PY
) || exit 1

# The manual shows examples/lp_example.c as it is.
"$python" - "$src/docs/library.md" "$src/examples/lp_example.c" <<'PY' || fail "docs/library.md's C example differs from examples/lp_example.c"
import sys
readme, example = open(sys.argv[1]).read(), open(sys.argv[2]).read()
sys.exit(0 if "```c\n" + example + "```" in readme else 1)
PY
cd "$dir"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror "$src/examples/lp_example.c" \
  $(pkg-config --cflags --libs looping-pendulum) -Wl,-rpath,"$libdir" -o example
[ "$(loaded ./example)" = "$(readlink -f "$libdir/liblp.so.1")" ] || fail "example links $(ldd ./example | grep liblp)"
./example > example.txt || fail "the example exited $?: $(cat example.txt)"
"$prefix/bin/lp" reduced --preset corrected --set bobs.M=0.05 --out cli.csv --json cli.json > /dev/null
"$python" - <<'PY' || fail "the example's numbers are not the CLI's"
import csv, json
out = open("example.txt").read()
rows = list(csv.DictReader(open("cli.csv")))
head = out.splitlines()[0]
y = float(head.split("heavy_y = ")[1].split()[0])
assert abs(y - float(rows[-1]["heavy_y"])) < 1e-9, (y, rows[-1]["heavy_y"])
s = json.load(open("cli.json"))
line = [l for l in out.splitlines() if l.startswith("final drop")][0]
assert abs(float(line.split()[2]) - s["final_drop"]) < 1e-6, line
report = json.loads(out[out.index("\n{") + 1:])
assert report["a"] == "corrected" and report["channels"]["heavy_y"]["rms"] > 0
print("ok   C example (pkg-config): heavy_y", y, "m as the installed lp's CSV; compare report parsed")
PY
mkdir cmk
cat > cmk/CMakeLists.txt <<CM
cmake_minimum_required(VERSION 3.18)
project(lp_example C)
find_package(looping-pendulum 1 REQUIRED)
add_executable(example $src/examples/lp_example.c)
target_link_libraries(example PRIVATE looping-pendulum::lp)
CM
cmake -S cmk -B cmk/build -DCMAKE_PREFIX_PATH="$prefix" > cmk.log 2>&1 && cmake --build cmk/build >> cmk.log 2>&1 \
  || { cat cmk.log; fail "the example does not build with find_package(looping-pendulum)"; }
cmk/build/example | head -1 | grep -q "^liblp 1.0.0" || fail "the CMake-built example"
echo "ok   C example (find_package(looping-pendulum), looping-pendulum::lp)"

export PYTHONPATH="$prefix/$pydir" PYTHONDONTWRITEBYTECODE=1
where=$("$python" -c "import looping_pendulum as lp; print(lp.__file__); lp.run('reduced')")
case $where in "$prefix"/*) ;; *) fail "imported $where, not the installed package" ;; esac
echo "ok   import looping_pendulum from $where"
LP_CLI="$prefix/bin/lp" LP_PYTEST_QUICK=1 MPLBACKEND=Agg \
  "$python" -m pytest -q -p no:cacheprovider "$src/python/tests" || fail "pytest on the installed package"
