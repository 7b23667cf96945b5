#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the Debian packages the harness needs; skips what is already there.
# Runs apt-get as root (directly, or through sudo).
set -eu
packages=(
  build-essential cmake pkg-config
  libode-dev libsundials-dev libcsv-dev libinih-dev libcjson-dev
  libplplot-dev plplot-driver-cairo libgd-dev libgsl-dev
  python3 parallel valgrind help2man
)
# Optional groups: `setup.sh fuzz` adds clang's libFuzzer and clang's OpenMP
# runtime (SUNDIALS' CMake config asks for OpenMP even with LP_OPENMP=OFF, and
# GCC's libgomp does not serve clang), `setup.sh python` what the Python
# package's tests, the notebook's run and the animation's GIF check need, `setup.sh bench` the
# other solvers lp bench compares against, `setup.sh cluster` a one-node Slurm
# for the cluster tests (ctest -L cluster: they start and stop their own
# munged, slurmctld and slurmd, in a network namespace that ip sets up).
cluster=0
for group in "$@"; do
  case $group in
    fuzz) packages+=(clang libclang-rt-14-dev libomp-dev) ;;
    python) packages+=(python3-numpy python3-pytest python3-matplotlib gifsicle python3-nbconvert
                       python3-ipykernel) ;;
    bench) packages+=(python3-scipy octave) ;;
    cluster) packages+=(slurm-wlm munge iproute2); cluster=1 ;;
    *) echo "setup.sh: unknown group $group (fuzz, python, bench, cluster)" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
[ "$(id -u)" = 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
# munge's and Slurm's package scripts start their system daemons; where no
# init system would stop them again (a chroot, a container) they would run on
# after we are done, so a policy-rc.d (Debian's switch for this) forbids it
# for the install when none is in place.
if [ $cluster = 1 ] && [ ! -e /usr/sbin/policy-rc.d ]; then
  $sudo sh -c 'printf "#!/bin/sh\nexit 101\n" > /usr/sbin/policy-rc.d && chmod 755 /usr/sbin/policy-rc.d'
  trap '$sudo rm -f /usr/sbin/policy-rc.d' EXIT
fi
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
