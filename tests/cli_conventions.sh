#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# lp's command-line conventions: --version; for every command, lp CMD --help
# and lp help CMD print its usage and every option the option table declares
# (lp __complete CMD); a misspelt option or command names the nearest one;
# the man page lists every command; the bash completion completes commands,
# options and an option's choices.
#   cli_conventions.sh LP COMPLETION_SCRIPT MAN_PAGE
set -u
lp=$1 completion=$2 man=$3
status=0
fail() { echo "FAIL $*"; status=1; }

"$lp" --version | grep -Eq '^lp \(looping-pendulum harness\) [0-9]+\.[0-9]+\.[0-9]+$' \
  || fail "lp --version: $("$lp" --version 2>&1)"

commands=$("$lp" __complete | grep -v '^help$')
names=()
for c in $commands; do
  names+=("$c")
  for sub in merge experiment; do
    "$lp" help "$c" "$sub" 2>/dev/null | head -1 | grep -q "^usage: lp $c $sub " && names+=("$c $sub")
  done
done
[ ${#names[@]} -ge 15 ] || fail "only ${#names[@]} commands: ${names[*]}"
for name in "${names[@]}"; do
  help=$("$lp" $name --help) || fail "lp $name --help exited $?"
  [ "$help" = "$("$lp" help $name)" ] || fail "lp help $name differs from lp $name --help"
  echo "$help" | head -1 | grep -q "^usage: lp $name" || fail "lp $name --help: no usage line"
  for opt in $("$lp" __complete $name | awk '{print $1}'); do
    echo "$help" | grep -Eq -- "^  (-h, )?$opt\b" || fail "lp $name --help does not list $opt"
  done
  grep -q "lp $name" "$man" || fail "the man page has no section for lp $name"
done
echo "ok   --version; --help and help for ${#names[@]} commands, each listing its options"

out=$("$lp" fit --fre rod.mu=0:1 2>&1); rc=$?
[ $rc = 2 ] && echo "$out" | grep -q "unknown option '--fre' (did you mean --free?)" \
  || fail "a misspelt option: exit $rc, $out"
out=$("$lp" reduce 2>&1); rc=$?
[ $rc = 2 ] && echo "$out" | grep -q "unknown command 'reduce' (did you mean reduced?)" \
  || fail "a misspelt command: exit $rc, $out"
out=$("$lp" reduced --zzzzzz 2>&1); rc=$?
[ $rc = 2 ] && echo "$out" | grep -q "unknown option '--zzzzzz' (lp reduced --help lists them)" \
  || fail "an unknown option with no near one: exit $rc, $out"
out=$("$lp" fit --data 2>&1); rc=$?
[ $rc = 2 ] && echo "$out" | grep -q -- "--data needs a value" || fail "a missing value: exit $rc, $out"
echo "ok   misspelt options and commands name the nearest; a missing value is named"

# The completion, in a bash with lp on PATH as the user has it.
complete_words() { # words... : COMPREPLY for the last word
  PATH=$(dirname "$lp"):$PATH bash -c '
    source "$1"; shift
    COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _lp; printf "%s\n" "${COMPREPLY[@]}"' \
    sh "$completion" "$@"
}
complete_words lp fi | grep -qx fit || fail "completion: lp fi -> fit"
complete_words lp fit --mo | grep -qx -- --model || fail "completion: lp fit --mo -> --model"
[ "$(complete_words lp fit --model '' | sort | tr '\n' ' ')" = "multibody reduced " ] \
  || fail "completion: lp fit --model -> reduced multibody: $(complete_words lp fit --model '')"
complete_words lp reduced --preset c | grep -qx corrected || fail "completion: --preset c -> corrected"
complete_words lp sweep merge --o | grep -qx -- --out || fail "completion: lp sweep merge --o -> --out"
echo "ok   bash completion: commands, options, choices"
exit $status
