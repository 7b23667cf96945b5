#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# liblp exports exactly the functions include/lp/lp.h declares with LP_API:
# every defined dynamic symbol (but the linker's own markers) must be
# declared there, and every declared function must be exported.
# usage: api_exports.sh LIBLP.so lp.h
set -eu
lib=$1 header=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
nm -D --defined-only "$lib" | awk '{print $NF}' |
  grep -v -x -E '__bss_start|_edata|_end|_init|_fini' | sort -u > "$tmp/exported"
# A declaration: LP_API, a return type, then the name before its "(".
sed -n 's/^LP_API [^(]*[ *]\([a-z_][a-z0-9_]*\)(.*/\1/p' "$header" | sort -u > "$tmp/declared"
status=0
if [ ! -s "$tmp/declared" ]; then
  echo "api_exports: no LP_API declarations found in $header" >&2
  exit 1
fi
extra=$(comm -23 "$tmp/exported" "$tmp/declared")
missing=$(comm -13 "$tmp/exported" "$tmp/declared")
if [ -n "$extra" ]; then
  echo "api_exports: $lib exports names that $header does not declare:" >&2
  echo "$extra" | sed 's/^/  /' >&2
  status=1
fi
if [ -n "$missing" ]; then
  echo "api_exports: $header declares names that $lib does not export:" >&2
  echo "$missing" | sed 's/^/  /' >&2
  status=1
fi
[ $status = 0 ] && echo "api_exports: $(wc -l < "$tmp/exported") names, each declared in lp.h"
exit $status
