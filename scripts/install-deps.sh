#!/usr/bin/env bash
# Installs every Debian package the build, the tests and the pipeline need. Idempotent: when all
# are present it only says so. As root it runs apt-get; otherwise it prints the one command to run
# and exits 2.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config git
  libeigen3-dev            # dense and sparse linear algebra
  libsuitesparse-dev       # CHOLMOD, UMFPACK, SPQR
  libopenblas-dev          # fast BLAS for CHOLMOD's supernodal path
  libcgal-dev              # mesh readers (OBJ, OFF, PLY, STL)
  tetgen                   # tetrahedral meshes for hexify
  nlohmann-json3-dev       # manifests
  libcli11-dev             # command lines
  catch2                   # unit tests (v2)
  libspectra-dev           # shift-invert eigen solver
  libpng-dev               # pictures
  libssl-dev               # SHA-256 (libcrypto)
  gmsh                     # loads the exported .msh in the tests
  python3 python3-jsonschema  # manifest validation in the tests
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

cmd="apt-get update && apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root:  sudo sh -c '$cmd'" >&2
  exit 2
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
