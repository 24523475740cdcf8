#!/usr/bin/env bash
# Installs the Debian 12 packages htloops needs, if any is missing (run as root).
#   scripts/install-deps.sh          build dependencies
#   scripts/install-deps.sh --tests  also GoogleTest, the referee's (tetgen, numpy, PHAT) and
#                                    Chromium for the viewer's browser test, ITK's example data (a real MRI)
#                                    and VTK's Python module (reads back the .vtp loops), and
#                                    what --python installs with pytest and meshio
#   scripts/install-deps.sh --python the Python module's (pybind11, numpy, venv, pip,
#                                    setuptools) and the batch mode's (Dask distributed)
set -euo pipefail
packages=(build-essential cmake libtet1.5-dev libcli11-dev nlohmann-json3-dev
          libegl-dev libopengl-dev libgl-dev libpng-dev libegl-mesa0 libgl1-mesa-dri
          libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libinsighttoolkit5-dev
          libopenvdb-dev libboost-iostreams-dev)
python_packages=(python3-dev pybind11-dev python3-numpy python3-venv python3-pip python3-setuptools
                 python3-distributed)
if [[ "${1:-}" == "--python" ]]; then
  packages+=("${python_packages[@]}")
fi
if [[ "${1:-}" == "--tests" ]]; then
  packages+=(libgtest-dev tetgen python3 python3-numpy python3-phat chromium insighttoolkit5-examples
            python3-vtk9 "${python_packages[@]}" python3-pytest python3-meshio)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
