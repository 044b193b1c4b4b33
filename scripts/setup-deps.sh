#!/usr/bin/env bash
# Installs IndoorKit's build and test dependencies from Debian 12 packages.
# Idempotent: skips what is installed and says what it installs.
# Usage: scripts/setup-deps.sh [--core]   (--core skips the optional test tools)
set -euo pipefail

core=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libgeographiclib-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libopencv-dev libtesseract-dev libleptonica-dev tesseract-ocr tesseract-ocr-eng tesseract-ocr-osd
  libosmesa6-dev libpcl-dev fonts-dejavu-core libxml2-dev libxml2-utils zlib1g-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libosmium2-dev libprotozero-dev
)
tools=(
  gdal-bin assimp-utils libassimp-dev python3 python3-networkx
  postgresql-15 postgresql-15-postgis-3 postgresql-15-pgrouting
)

want=("${core[@]}")
[ "${1:-}" = "--core" ] || want+=("${tools[@]}")

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup-deps: all ${#want[@]} packages are installed"
  exit 0
fi

echo "setup-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup-deps: done"
