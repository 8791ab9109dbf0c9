#!/usr/bin/env bash
# Installs the Debian 12 packages rebay needs, only those missing.
# Works as root on a fresh machine (runs `apt-get update` only when something must be installed);
# as another user it prefixes sudo.
set -euo pipefail

packages=(
  # build
  cmake g++ make pkg-config
  # the framework and adaptors
  libeigen3-dev libgmp-dev
  libopenvdb-dev libboost-iostreams-dev libtbb-dev
  libvtk9-dev
  libtomlplusplus-dev libcli11-dev libmuparser-dev libfmt-dev libcairo2-dev
  # tests and benchmarks
  libgtest-dev libbenchmark-dev python3 python3-meshio
  clang libclang-rt-14-dev
  # peers, for benchmarks and cross-checks only
  libcgal-dev gmsh tetgen
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
