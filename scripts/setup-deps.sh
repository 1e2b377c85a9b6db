#!/usr/bin/env bash
# Installs the Debian packages arflow needs. Idempotent and quick when everything is present:
# it asks dpkg first and runs apt-get (update + install) only for what is missing.
# The one list of apt packages for every make target and for CI.
set -euo pipefail

PACKAGES=(
  build-essential cmake ccache pkg-config
  libtorch-dev            # LibTorch 1.13 (CPU)
  libopenblas0-pthread    # without it Debian's libtorch runs reference BLAS: ~10x slower matmuls
  libhdf5-dev             # ReGenNet-format datasets (HDF5 C++ API)
  libzip-dev              # .npz files
  nlohmann-json3-dev      # config.json, log.jsonl, --json outputs
  libcli11-dev            # the command line
  libgtest-dev libgmock-dev
  libbenchmark-dev        # make bench
  libgif-dev              # arflow render --out FILE.gif
  libpng-dev              # arflow render --out FILE.png (contact sheets)
  libeigen3-dev           # small fixed-size geometry in the synthetic benchmark generator
  python3-numpy           # tests check that numpy.load reads our .npy/.npz files
  python3-dev pybind11-dev python3-torch  # the Python package (python/): Debian's PyTorch, on the same libtorch
  python3-pytest python3-h5py             # its tests (pytest; h5py reads the .h5 files our reader reads)
  chromium                # tests open the HTML viewer in headless Chromium and take screenshots
  clang libfuzzer-14-dev  # make fuzz: libFuzzer harnesses with ASan + UBSan (fuzz/)
  clang-format            # the format check (scripts/check-format.sh, .clang-format)
  assimp-testmodels       # real motion capture: two CMU clips (BVH) for the retargeting tests (CMU: no restriction on use)
  libgloo-dev             # the headers of c10d's Gloo process group (arflow train --nproc; the code is in libtorch)
  libboost-dev            # arflow serve: Boost.Beast (HTTP, WebSocket) and Asio, header-only
  python3-websockets python3-pil  # arflow serve's tests and load benchmark (the client; reading screenshots)
)
# node + npm for web/ (three.js: the viewer's bundle and the BVH test's reader). The machines
# ship Node.js 20 and npm; Debian's packages only where they are missing.
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then PACKAGES+=(nodejs npm); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup-deps: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q >&2
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
fi

# The npm packages of web/ (package-lock.json pins them), installed again only when the lock changed.
web="$(dirname "$0")/../web"
stamp="$web/node_modules/.arflow-lock"
if ! cmp -s "$web/package-lock.json" "$stamp"; then
  echo "setup-deps: npm ci in web/" >&2
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error >&2)
  cp "$web/package-lock.json" "$stamp"
fi
