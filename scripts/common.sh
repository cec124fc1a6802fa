# Shared by the set-up scripts: install what is missing from Debian, then configure and build.
# Sourced, not run. ASCENT_BUILD_DIR and ASCENT_BUILD_TYPE may be set by the caller.
set -euo pipefail

ascent_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ascent_build="${ASCENT_BUILD_DIR:-$ascent_root/build}"

ascent_packages=(
  cmake make g++ pkg-config
  qt6-base-dev qt6-charts-dev libqt6opengl6-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools
  qt6-translations-l10n libgl-dev libdeflate-dev libeigen3-dev libboost-dev fonts-dejavu-core
  # tests/install: the validators of the installed files, and what cpack -G DEB needs (dpkg-shlibdeps, file)
  desktop-file-utils appstream shared-mime-info groff-base man-db dpkg-dev file
  # the Python module and its tests (pandas: the README's example of --export-data)
  python3-dev pybind11-dev python3-numpy python3-jsonschema python3-matplotlib python3-pandas python3-nbformat
)

ascent_install_packages() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing missing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Debian's Python, the one its python3-* packages are for, rather than another that comes first on PATH.
ascent_python="$(command -v /usr/bin/python3 || command -v python3 || true)"

ascent_configure_and_build() {
  ascent_install_packages "${ascent_packages[@]}"
  cmake -S "$ascent_root" -B "$ascent_build" -DCMAKE_BUILD_TYPE="${ASCENT_BUILD_TYPE:-RelWithDebInfo}" \
    ${ascent_python:+-DPython3_EXECUTABLE="$ascent_python"} >/dev/null
  cmake --build "$ascent_build" -j"$(nproc)" "$@"
}
