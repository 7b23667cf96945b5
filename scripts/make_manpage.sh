#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# lp(1), made from the program itself: help2man reads `lp --help` and
# `lp --version`, and a COMMANDS section holds `lp help CMD` for every
# command, so that the page lists each option with its default and unit.
#   make_manpage.sh LP OUT.1
set -eu
lp=$1 out=$2
inc=$(mktemp)
trap 'rm -f "$inc"' EXIT
{
  printf '[COMMANDS]\n'
  "$lp" __complete | grep -v '^help$' | while read -r cmd; do
    for sub in "" merge experiment; do
      name=$cmd${sub:+ $sub}
      "$lp" help $name > /dev/null 2>&1 || continue
      # "lp help sweep merge" and "lp help sweep" differ; skip a word that is not a command
      [ -n "$sub" ] && ! "$lp" help $name | head -1 | grep -q "^usage: lp $name " && continue
      printf '.SS "lp %s"\n.nf\n' "$name"
      "$lp" help $name | sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\&'/"
      printf '.fi\n'
    done
  done
  printf '[ENVIRONMENT]\n.TP\n.B LP_DATA_DIR\nThe folder of the shipped data (scenarios/, reference/, examples/, bench/), when it is not share/looping-pendulum beside the program.\n'
  printf '[SEE ALSO]\nThe manual in the docs/ folder of the source; the report: A. Daruka, G. Gomathinayagam, A. Agarwal, "Modelling the non-linear dynamics of the looping pendulum", arXiv:2506.21644.\n'
} > "$inc"
help2man --no-info --section=1 --name="the looping-pendulum harness: reduced model, multibody chain, and their divergence" \
  --include="$inc" --output="$out" "$lp"
