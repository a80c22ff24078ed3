# Shared set-up for ./run.sh and ./test.sh (sourced): install the Debian packages compax needs when
# any is missing (as root, apt-get), then configure and build build/. Idempotent and quick when
# everything is already there.
set -euo pipefail
COMPAX_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
COMPAX_PACKAGES=(build-essential cmake pkg-config git
  petsc-dev libgmsh-dev gmsh libhdf5-openmpi-dev libeigen3-dev libyaml-dev googletest libgtest-dev
  libopenblas0-serial
  python3-meshio python3-matplotlib python3-numpy python3-h5py python3-pytest python3-yaml)

compax_install_packages() {
  local missing=()
  for p in "${COMPAX_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "compax: installing missing Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "compax: error: packages missing and not running as root: ${missing[*]}" >&2
    return 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

compax_build() {
  local jobs
  jobs=$(nproc 2>/dev/null || echo 2)
  if [ ! -f "$COMPAX_ROOT/build/CMakeCache.txt" ]; then
    cmake -S "$COMPAX_ROOT" -B "$COMPAX_ROOT/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$COMPAX_ROOT/build" -j"$jobs" -- --no-print-directory >/dev/null
}

compax_install_packages
compax_build
