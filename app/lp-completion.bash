# SPDX-License-Identifier: GPL-3.0-or-later
# bash completion for lp, the looping-pendulum harness. Installed as
# share/bash-completion/completions/lp. It asks lp itself (lp __complete)
# for the commands and each command's options, so it never falls out of
# step with the option tables.
_lp() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}
  local lp=${COMP_WORDS[0]}
  COMPREPLY=()
  if [ "$COMP_CWORD" -eq 1 ]; then
    COMPREPLY=($(compgen -W "$("$lp" __complete 2>/dev/null) --help --version" -- "$cur"))
    return 0
  fi
  local cmd=${COMP_WORDS[1]}
  [ "$cmd" = help ] && { COMPREPLY=($(compgen -W "$("$lp" __complete 2>/dev/null)" -- "$cur")); return 0; }
  case "$cmd ${COMP_WORDS[2]}" in
    "sweep merge" | "study experiment") cmd="$cmd ${COMP_WORDS[2]}" ;;
  esac
  local table
  table=$("$lp" __complete $cmd 2>/dev/null) || return 0
  # The value of the option before the cursor: its choices, a file, a folder.
  local line
  line=$(printf '%s\n' "$table" | awk -v o="$prev" '$1 == o')
  if [ -n "$line" ]; then
    set -- $line
    case $2 in
      choice) shift 2; COMPREPLY=($(compgen -W "$*" -- "$cur")); return 0 ;;
      file) COMPREPLY=($(compgen -f -- "$cur")); return 0 ;;
      dir) COMPREPLY=($(compgen -d -- "$cur")); return 0 ;;
      word) return 0 ;;
    esac
  fi
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$(printf '%s\n' "$table" | awk '{print $1}')" -- "$cur"))
  else
    COMPREPLY=($(compgen -f -- "$cur"))
  fi
  return 0
}
complete -F _lp lp
