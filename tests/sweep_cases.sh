#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# lp sweep's promises, each checked against an unsharded, uninterrupted,
# single-thread run of the same grid (byte for byte):
#   threads   1 and 2 threads give the same file (reduced; threads_multibody: the chain)
#   shards    two shards run under GNU parallel, merged, give the same file
#   resume    a sweep killed with SIGINT keeps its finished rows, --resume completes it
#   failures  a bad point is a row with its status and message; the others run
set -u
lp=$1 case=$2
# shellcheck source=tests/case_lib.sh
. "$(dirname "$0")/case_lib.sh"
in_temp_dir
grid=(--preset corrected --vary bobs.mass_ratio=3:40:25 --vary rod.mu=0.05:0.5:16)
case $case in
  threads)
    "$lp" sweep "${grid[@]}" --threads 1 --out one.csv > /dev/null || fail "1-thread sweep"
    "$lp" sweep "${grid[@]}" --threads 2 --out two.csv > /dev/null || fail "2-thread sweep"
    cmp one.csv two.csv || fail "1 and 2 threads differ"
    [ "$(wc -l < one.csv)" = 401 ] || fail "expected 400 rows and a header"
    grep -q ",arrested," one.csv || fail "no arrested point in the grid"
    echo "ok: 400 points, 1 and 2 threads identical" ;;
  threads_multibody)
    # ODE worlds stepped on two threads at once (each world has its own
    # threading implementation; ODE's default one is process-wide).
    mb=(--model both --preset corrected --vary bobs.mass_ratio=5,8,12,20 --set string.length=0.3
        --set string.mass=1.8e-4 --set release.free_length=0.2 --set multibody.segments=60
        --set run.t_end=0.06)
    "$lp" sweep "${mb[@]}" --threads 1 --out one.csv > /dev/null || fail "1-thread multibody sweep"
    "$lp" sweep "${mb[@]}" --threads 2 --out two.csv > /dev/null || fail "2-thread multibody sweep"
    cmp one.csv two.csv || fail "1 and 2 threads differ"
    [ "$(grep -c ',completed,' one.csv)" -ge 4 ] || fail "expected the multibody points to complete"
    echo "ok: 4 multibody points, 1 and 2 threads identical" ;;
  shards)
    command -v parallel > /dev/null || fail "GNU parallel (Debian package parallel) is not installed"
    "$lp" sweep "${grid[@]}" --threads 1 --out all.csv > /dev/null || fail "unsharded sweep"
    parallel --will-cite "$lp" sweep "${grid[@]}" --threads 1 --shard {}/2 --out shard{}.csv \
      ::: 1 2 > /dev/null || fail "parallel shards"
    [ "$(wc -l < shard1.csv)" = 201 ] && [ "$(wc -l < shard2.csv)" = 201 ] || fail "shard sizes"
    "$lp" sweep merge --out merged.csv shard2.csv shard1.csv || fail "merge"
    cmp all.csv merged.csv || fail "merged shards differ from the unsharded sweep"
    if "$lp" sweep merge --out bad.csv shard1.csv 2> err.txt; then fail "merge of one shard of two"; fi
    grep -q "hold 200 of 400 points" err.txt || fail "merge did not say what is missing"
    echo "ok: 2 shards under GNU parallel merge to the unsharded sweep" ;;
  resume)
    big=(--preset corrected --vary bobs.mass_ratio=3:40:200 --vary rod.mu=0.05:0.5:100)
    "$lp" sweep "${big[@]}" --threads 1 --out full.csv > /dev/null || fail "uninterrupted sweep"
    interrupt_sweep INT cut.csv 2000 "${big[@]}"
    [ "$rc" -ne 0 ] || fail "the sweep finished before it could be interrupted"
    [ -f cut.csv ] && fail "an interrupted sweep left a partial cut.csv"
    rows=$(($(wc -l < cut.csv.journal) - 1))
    [ $rows -gt 0 ] && [ $rows -lt 20000 ] || fail "journal holds $rows rows"
    # Every finished row is intact: it appears verbatim in the uninterrupted sweep.
    tail -n +2 cut.csv.journal | head -n $((rows - 1)) | sort > journal_rows.txt
    tail -n +2 full.csv | sort > full_rows.txt
    [ -z "$(comm -23 journal_rows.txt full_rows.txt)" ] || fail "journal rows differ from the sweep's"
    "$lp" sweep "${big[@]}" --threads 2 --resume --out cut.csv > resume.txt || fail "resume"
    grep -Eq "resumed" resume.txt || fail "resume did not report the resumed points"
    cmp full.csv cut.csv || fail "resumed sweep differs from the uninterrupted one"
    [ -f cut.csv.journal ] && fail "journal left after a finished sweep"
    echo "ok: interrupted after $rows rows (exit $rc), resumed to the identical file" ;;
  failures)
    "$lp" sweep --preset corrected --vary rod.radius=-0.001,0.003 --vary bobs.mass_ratio=5,2000 \
      --out f.csv > out.txt || fail "a sweep with bad points must still succeed"
    [ "$(wc -l < f.csv)" = 5 ] || fail "every point needs its row"
    grep -q '^0,4,-0.001,5,bad-input,.*rod radius must be > 0' f.csv || fail "bad point row"
    grep -q '^2,4,0.003,5,arrested,' f.csv || fail "good point row"
    grep -q "2 failed" out.txt || fail "the summary counts the failed points"
    # A point fails where any of its runs fails: here only the --also-preset's
    # (paper winds fully at M = 0.4 kg, exit 3 alone; corrected ends wound).
    "$lp" sweep --preset corrected --also-preset paper --set release.theta0=-1.5707963 \
      --set rod.radius=0.003 --set release.free_length=0.15 --set run.t_end=0.6 \
      --vary bobs.M=0.4,0.03 --out a.csv > out.txt || fail "the --also-preset sweep"
    grep -q '^0,2,0.4,wound,.*,failed,' a.csv || fail "the point where only paper fails"
    grep -q "1 failed" out.txt || fail "the summary counts a point whose --also-preset run failed"
    # With --uncertain the sample columns come first; the count still finds the status.
    "$lp" sweep --vary bobs.M=-0.01,0.03 --uncertain rod.mu=0.01 --samples 2 --out u.csv \
      > out.txt || fail "the Monte Carlo sweep"
    grep -q "2 failed" out.txt || fail "the summary counts the failed samples of a Monte Carlo sweep"
    echo "ok: bad points recorded, good points run, a point failed where any of its runs failed" ;;
  *) fail "unknown case $case" ;;
esac
