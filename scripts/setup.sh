#!/usr/bin/env bash
# Installs exactly the Debian 12 packages taugait uses (as root, or through sudo), then
# configures and builds. Idempotent: when everything is present it only runs the build.
#   scripts/setup.sh [--build-dir DIR] [--build-type TYPE] [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
build_type=RelWithDebInfo
do_build=1
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build_dir=$2; shift 2 ;;
    --build-type) build_type=$2; shift 2 ;;
    --no-build) do_build=0; shift ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config git
  libfastrtps-dev fastddsgen fastdds-tools     # Fast DDS 2.9, its IDL generator and CLI
  libbullet-dev libbullet-extras-dev           # Bullet 3.24 (double precision: bullet-float64)
  liburdfdom-dev liburdfdom-tools              # URDF parser, check_urdf
  libeigen3-dev
  libyaml-cpp-dev libcli11-dev libspdlog-dev libfmt-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev                  # libFuzzer targets with ASan/UBSan (scripts/fuzz.sh)
  clang-format                                 # the format check of the test suite (.clang-format)
  clang-tidy                                   # the static checks of the test suite (.clang-tidy, scripts/tidy.sh)
  iproute2 util-linux                          # ip, unshare: the private network namespace of the tests
  tshark                                       # the wire witness in the tests
  cyclonedds-dev cyclonedds-tools              # another vendor's DDS and idlc: the interoperability tests
  graphviz                                     # genome and substrate drawings (dot -Tsvg)
  openssl libssl-dev                           # certificates for the secure profile; the security check
  libzstd-dev liblz4-dev zlib1g-dev            # MCAP recordings: zstd/lz4 chunk compression, CRC-32
  libcpp-httplib-dev nlohmann-json3-dev        # taugait view: HTTP server with server-sent events, JSON
  chromium                                     # the view's browser tests and `taugait render` (headless)
  ffmpeg                                       # `taugait render`: frames to GIF / MP4
  python3 python3-matplotlib python3-numpy     # figures
  python3-yaml                                 # bench/multihost_dispatch.py reads dispatch.yaml
  pybind11-dev python3-dev python3-pytest      # the Python module (python/) and its tests
  munge slurmctld slurmd slurm-client          # deploy/slurm: a real one-node Slurm in the tests
  systemd                                      # systemd-analyze verify: deploy/systemd's units
  python3-pandas                               # its tables as DataFrames (optional for users; tested here)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  # tshark asks whether non-root users may capture; the default (no) is what we want.
  echo "wireshark-common wireshark-common/install-setuid boolean false" | $sudo debconf-set-selections
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi

# Node.js and npm: the view's page is bundled at build time, and the interoperability and
# browser tests run Node.js scripts. A machine that already has node and npm (e.g. from another
# Node.js distribution) keeps them; Debian's otherwise.
if ! command -v node > /dev/null || ! command -v npm > /dev/null; then
  echo "setup: installing nodejs npm"
  sudo=""
  [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends nodejs npm
fi
# npm packages, each folder from its pinned package-lock.json: the view's page (three.js,
# urdf-loader, uPlot, esbuild: bundled at build time), the interoperability witnesses, and the
# browser tests' driver (playwright-core, which uses Debian's chromium: it downloads no browser).
for dir in services/view/web tests/interop/js tests/view/js; do
  if [[ ! -f $dir/node_modules/.package-lock.json ]] || [[ $dir/package-lock.json -nt $dir/node_modules/.package-lock.json ]]; then
    (cd "$dir" && npm ci --no-audit --no-fund --loglevel=error)
  fi
done

if [[ $do_build -eq 1 ]]; then
  # The configure log stays in the build tree, beside what it configured.
  mkdir -p "$build_dir"
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" > "$build_dir/configure.log" 2>&1 ||
    { cat "$build_dir/configure.log"; exit 1; }
  cmake --build "$build_dir" -j"$(nproc)"
fi
