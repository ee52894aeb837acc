#!/usr/bin/env bash
# Installs the Debian 12 packages locoid builds, tests and reports with. Nothing else is
# downloaded. Packages already installed are left alone; `apt-get update` runs only when something
# is missing; sudo is used only when not running as root.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libopenblas-dev liblapacke-dev libhdf5-dev
  libgtest-dev libbenchmark-dev librapidcheck-dev libcli11-dev nlohmann-json3-dev
  libsdp-dev libslicot-dev libopenmpi-dev openmpi-bin
  python3 python3-numpy python3-h5py python3-matplotlib
  clang libclang-rt-14-dev clang-format chromium libjs-three
  pybind11-dev python3-pybind11 python3-pytest python3-dev
  curl unzip zip python3-venv python3-skbuild dpkg-dev
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "bootstrap: all ${#packages[@]} packages are installed"
  exit 0
fi

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "bootstrap: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
echo "bootstrap: installing ${missing[*]}"
"${sudo[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
