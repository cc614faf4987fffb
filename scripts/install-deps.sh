#!/usr/bin/env bash
# Installs every Debian package Candela needs to build, test and run. Idempotent: packages already
# present are skipped, so running it twice costs one dpkg query.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libembree-dev libopenexr-dev libopencolorio-dev opencolorio-tools openexr
  catch2 libtbb-dev nlohmann-json3-dev libcli11-dev
  colord-data libbenchmark-dev
  libopenimageio-dev libpng-dev libfreetype-dev fonts-dejavu-core
  openimageio-tools  # oiiotool, for the README's examples of tagged images (not the build)
  libassimp-dev  # scene_io: meshes (PLY, glTF 2.0, OBJ with MTL, ...)
  libopenmpi-dev openmpi-bin  # renders spread over ranks (app/mpi_*, SPEC.md section 8)
  chromium  # tests/validation: the validate report opened in headless Chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
