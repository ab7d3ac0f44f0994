#!/usr/bin/env bash
# Installs the Debian packages arcbench needs, only when one is missing (so that ./run.sh and
# ./test.sh are quick when everything is in place).  Debian 12, as root (or with sudo).
#   tools/ensure-packages.sh          what building, running and reporting need
#   tools/ensure-packages.sh --tests  and what only the tests use: TeX Live, to compile the
#                                     report's figures.tex; pytest, pandas and matplotlib for
#                                     the Python module's tests and its documented example
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libboost-dev nlohmann-json3-dev libcli11-dev libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev
  libvulkan-dev mesa-vulkan-drivers glslang-tools spirv-tools vulkan-validationlayers vulkan-tools
  gnuplot-nox python3 poppler-utils
  python3-dev pybind11-dev python3-numpy
)
if [ "${1:-}" = "--tests" ]; then
  packages+=(texlive-latex-base texlive-latex-recommended texlive-science python3-pytest python3-pandas python3-matplotlib)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "arcbench: installing missing Debian packages: ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
