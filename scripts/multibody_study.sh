#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The multibody model's measured study: candidate configurations against the
# analytic cases, segment length against the rod radius, the time step and
# the rotary-inertia regularisation, convergence of the looping run, the
# looping runs at the report's four mass ratios, and the cost per step.
# Writes a study_SECTION.md per section into results/multibody/ (and the raw rows beside them).
#   scripts/multibody_study.sh [BUILD_DIR] [section...]
# Sections: candidates seglen timestep converge looping cost defaults mode3d
# (all by default). One simulation at a time (one core); the whole study takes about
# 50 minutes on one core, most of it the capsule-chain rows.
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build-mb}
shift || true
sections=${*:-candidates seglen timestep converge looping cost defaults mode3d}
study=$build/tests/multibody/mb_study
out=$here/results/multibody
mkdir -p "$out"
[ -x "$study" ] || { echo "no $study: build first (cmake --build $build -j1)" >&2; exit 2; }

case_header() {
  echo "| case | expected | measured | error | bound | result | N | dt (s) | wall (s) | steps |"
  echo "|---|---|---|---|---|---|---|---|---|---|"
}
loop_header() {
  echo "| M/m | status | arrest time (s) | arrest drop (m) | final drop (m) | final - arrest (m) | max wrap (rad) | min free length (m) | max drop (m) | steps | wall (s) | wrap past 2 pi at (s) |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
}
# run_cases TITLE CASES... -- SETS...
run_cases() {
  local title=$1; shift
  local cases=()
  while [ "$1" != "--" ]; do cases+=("$1"); shift; done
  shift
  echo
  echo "#### $title"
  echo
  echo "settings: \`${*:-(defaults)}\`"
  echo
  case_header
  for c in "${cases[@]}"; do "$study" case "$c" "$@" 2>>"$out/study_errors.txt" || true; done
}

for section in $sections; do
  file=$out/study_$section.md
  echo "== $section -> $file" >&2
  {
    case $section in
    candidates)
      echo "### Candidate configurations on the analytic cases"
      echo
      echo "The drape geometry of the cases (0.3 m string, 3 mm rod, 90 segments of 3.3 mm);"
      echo "each table changes one thing from the probe's chain towards the default. A-J are"
      echo "capsule chains (chain = capsules, the default until the bead chain, K, replaced it)."
      C="atwood capstan_pi capstan_3pi"
      K=multibody.chain=capsules
      run_cases "A. probe's chain: ODE's contact point on the capsule surface, dContactApprox1, physical inertia" $C -- $K \
        multibody.contact_point=surface multibody.friction=approx1 multibody.polygon_friction=false multibody.rotary_inertia_scale=1
      run_cases "B. contact point moved onto the segment axis (the probe's lead), dContactApprox1" $C -- $K \
        multibody.contact_point=axis multibody.friction=approx1 multibody.polygon_friction=false multibody.rotary_inertia_scale=1
      run_cases "C. axis contact, lagged Coulomb bound" $C -- $K \
        multibody.contact_point=axis multibody.friction=lagged multibody.polygon_friction=false multibody.rotary_inertia_scale=1
      run_cases "D. joint (end-cap) contacts, dContactApprox1" $C -- $K \
        multibody.contact_point=joint multibody.friction=approx1 multibody.polygon_friction=false
      run_cases "E. joint contacts, lagged bound" $C -- $K \
        multibody.contact_point=joint multibody.friction=lagged multibody.polygon_friction=false
      run_cases "F. joint contacts, lagged bound, polygon friction (the capsule default)" $C -- $K
      run_cases "G. F with QuickStep, 100 iterations" $C -- $K multibody.solver=quick multibody.iterations=100
      run_cases "H. F with QuickStep, 400 iterations" $C -- $K multibody.solver=quick multibody.iterations=400
      run_cases "I. F with joint softness of a real string (EA 1000 N, damping 0.1 N s)" $C -- $K \
        multibody.joint_stiffness=1000 multibody.joint_damping=0.1
      run_cases "J. F without the speculative contact margin" $C -- $K multibody.contact_margin=0
      run_cases "K. F as a bead chain: each capsule's mass at its joints, double-ball links (the default)" $C --
      run_cases "L. K with QuickStep, 200 iterations" $C -- multibody.solver=quick multibody.iterations=200
      ;;
    seglen)
      echo "### Segment length against the rod radius (default configuration)"
      echo
      echo "Wrap centreline radius 3.49 mm; s = 0.3 m / N. Chord angle 2 asin(s / 2 r)."
      for n in 60 90 120 180; do
        run_cases "N = $n (s = $(awk -v n=$n 'BEGIN{printf "%.2f", 300/n}') mm)" capstan_pi capstan_3pi -- multibody.segments=$n
      done
      run_cases "N = 90 without polygon friction" capstan_pi capstan_3pi -- multibody.segments=90 multibody.polygon_friction=false
      run_cases "N = 180 without polygon friction" capstan_pi capstan_3pi -- multibody.segments=180 multibody.polygon_friction=false
      ;;
    timestep)
      echo "### Time step (looping run, M/m = 7.88; beads at the default N = 250, capsules at N = 200)"
      echo
      echo "ODE moves the geometry explicitly, so a taut chain's zig-zag mode is stable only"
      echo "for dt below about sqrt(m_seg s / T); auto_substep (on) splits a step past it."
      echo "For capsules the mode's inertia is the segments' rotary inertia, and"
      echo "rotary_inertia_scale k raises their radius of gyration to s sqrt(k / 12); a bead"
      echo "chain's is its beads' mass (the equivalent of k = 3)."
      echo
      echo "| chain | rotary_inertia_scale | dt (s) | status | arrest time (s) | arrest drop (m) | final drop (m) | final - arrest (m) | max wrap (rad) | min free length (m) | max drop (m) | steps | wall (s) | wrap past 2 pi at (s) |"
      echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
      for cfg in "beads - 2e-5" "beads - 4e-5" "beads - 8e-5" "capsules 1 2e-5" "capsules 1 4e-5" "capsules 10 4e-5" "capsules 10 8e-5" "capsules 30 7e-5" "capsules 100 1.25e-4"; do
        set -- $cfg
        k=$2; [ "$k" = - ] && k=10
        n=250; [ "$1" = capsules ] && n=200
        row=$("$study" loop 7.88 multibody.segments=$n multibody.chain=$1 multibody.rotary_inertia_scale=$k multibody.dt=$3 2>&1 | tail -1 | sed 's/^| 7.88 |//')
        echo "| $1 | $2 | $3 |$row"
      done
      ;;
    converge)
      echo "### Convergence of the looping run (M/m = 7.88)"
      echo
      echo "The default is N = 250, dt = 4e-5 s (auto-substepped)."
      echo
      loop_header | sed 's/^| M\/m |/| N, dt |/'
      for cfg in "120 4e-5" "150 4e-5" "200 4e-5" "250 4e-5" "250 2e-5" "300 4e-5" "400 4e-5" "500 4e-5"; do
        set -- $cfg
        row=$("$study" loop 7.88 multibody.segments=$1 multibody.dt=$2 2>&1 | tail -1 | sed 's/^| 7.88 |//')
        echo "| $1, $2 |$row"
      done
      ;;
    looping)
      echo "### The looping runs (experimental setup, default configuration)"
      echo
      echo "All at the default dt (4e-5 s); auto_substep splits the steps where the catch"
      echo "pulls the heavy side harder (peak tension ~1.3, 3, 6, 7+ N at the four ratios)."
      echo
      loop_header
      for r in 7.88 12.92 18.16 29.03; do
        "$study" loop $r --out "$out/looping_$r.csv" 2>&1 | tail -1
      done
      echo
      echo "M/m = 7.88 does not wind a full turn within the default t_end = 0.4 s; run on to 0.5 s:"
      echo
      loop_header | sed 's/^| M\/m |/| M\/m, t_end |/'
      row=$("$study" loop 7.88 run.t_end=0.5 2>&1 | tail -1 | sed "s/^| 7.88 |//")
      echo "| 7.88, 0.5 s |$row"
      echo
      echo "The capsule chain (chain = capsules, N = 200: its cost grows as N^3.8 with the step"
      echo "tied to the segment) at M/m = 7.88, and the bead chain at the same N:"
      echo
      loop_header | sed 's/^| M\/m |/| M\/m, chain |/'
      row=$("$study" loop 7.88 multibody.chain=capsules multibody.segments=200 2>&1 | tail -1 | sed "s/^| 7.88 |//")
      echo "| 7.88, capsules N = 200 |$row"
      row=$("$study" loop 7.88 multibody.segments=200 2>&1 | tail -1 | sed "s/^| 7.88 |//")
      echo "| 7.88, beads N = 200 |$row"
      ;;
    cost)
      echo "### Cost per step (dWorldStep, looping geometry, default configuration)"
      echo
      for chain in beads capsules; do
        echo
        echo "chain = $chain"
        echo
        echo "| N | dt (s) | ms per step | us per segment-step | real-time factor |"
        echo "|---|---|---|---|---|"
        for n in 50 100 200 400; do
          "$study" cost $n multibody.chain=$chain 2>&1 | tail -1
        done
      done
      ;;
    mode3d)
      echo "### The 3D mode (multibody.planar = false, chain = capsules: the string may leave"
      echo "the plane and spiral along the rod, segment self-collision on)"
      echo
      echo "String-on-string contacts are frictionless (with friction, as dContactApprox1"
      echo "coefficients, the 3 pi helix blew up at 0.10 s)."
      run_cases "capstan cases, N = 120, 3D" capstan_pi capstan_3pi -- multibody.segments=120 multibody.planar=false multibody.chain=capsules
      echo
      echo "#### The looping run in 3D (M/m = 7.88, capsules at N = 200, defaults otherwise)"
      echo
      loop_header
      "$study" loop 7.88 multibody.planar=false multibody.chain=capsules multibody.segments=200 2>&1 | tail -1
      ;;
    defaults)
      echo "### The analytic cases with the default configuration"
      run_cases "validation cases (each case's own N; dt and the rest at the defaults except where the case sets them)" \
        atwood hold slip pendulum energy energy_no_rod --
      run_cases "capstan cases at N = 120 (as in ctest)" capstan_pi capstan_3pi -- multibody.segments=120
      run_cases "the no-rod energy case at the default dt (its own 2.5e-4 s lets the snap pull the links apart)" energy_no_rod -- multibody.dt=4e-5
      ;;
    esac
  } > "$file"
done
echo "done: $out/study_*.md" >&2
