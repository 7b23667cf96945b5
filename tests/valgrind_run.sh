#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs a command under valgrind memcheck in a fresh directory: any invalid
# access, use of uninitialised memory or definite leak fails (exit 99).
set -u
here=$(dirname "$(readlink -f "$0")")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 2
valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite \
  --suppressions="$here/valgrind.supp" \
  --show-leak-kinds=definite --track-origins=yes --trace-children=yes -q "$@"
