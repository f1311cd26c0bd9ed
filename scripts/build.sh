#!/usr/bin/env bash
# Shared by scripts/run and scripts/test: install missing packages, configure and build (Release,
# into build/). Set AG_PRESET=debug|asan for another preset. Sourced, not run.
set -euo pipefail
AG_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
AG_PRESET=${AG_PRESET:-release}
# shellcheck source=scripts/deps.sh
source "$AG_ROOT/scripts/deps.sh"

ag_build() {
  ag_install_deps
  cd "$AG_ROOT"
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake --preset "$AG_PRESET" >/dev/null
  cmake --build --preset "$AG_PRESET" -j "$jobs"
}
