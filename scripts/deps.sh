#!/usr/bin/env bash
# Installs the Debian 12 packages ActiveGaze needs, only those that are missing.
# Idempotent and quiet when everything is present. Works as root or through sudo.
# Sourced by scripts/run and scripts/test; can also be run on its own.
set -euo pipefail

AG_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  qtbase5-dev libqt5charts5-dev libqt5serialport5-dev libqt5opengl5-dev
  qttools5-dev qttools5-dev-tools
  libopencv-dev libopencv-contrib-dev opencv-data
  libeigen3-dev
  libvtk9-dev libvtk9-qt-dev
  libdlib-dev libdlib-data
  nlohmann-json3-dev
  cyclonedds-dev cyclonedds-tools
  dpkg-dev binutils file
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev
  xvfb xauth libgl1-mesa-dri libglx-mesa0 fonts-dejavu-core fonts-ipafont-gothic
)

ag_missing_packages() {
  local p
  for p in "${AG_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
      echo "$p"
    fi
  done
}

ag_install_deps() {
  local missing
  mapfile -t missing < <(ag_missing_packages)
  [ "${#missing[@]}" -eq 0 ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "activegaze: missing packages (${missing[*]}) and no root or sudo to install them" >&2
      return 1
    fi
  fi
  echo "activegaze: installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  ag_install_deps
fi
