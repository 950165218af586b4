#!/usr/bin/env bash
# setup.sh - install what the project needs from Debian's packages (as root, or with sudo)
# and configure + build it.  Safe to run again: apt only installs what is missing.
#
#   scripts/setup.sh [BUILD_DIR]      (default: build)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"

packages=(
  build-essential cmake pkg-config            # toolchain
  liblcm-dev liblcm-bin                       # LCM library, lcm-gen, lcm-logger, lcm-logplayer
  libglib2.0-dev                              # lcm.pc needs it; analysis_node: SHA-256
  libgsl-dev libyaml-dev                      # numerics, configuration
  libcairo2-dev                               # pictures
  iproute2 util-linux                         # ip, unshare: private network namespaces for tests
  parallel                                    # GNU parallel: parameter sweeps (scripts/sweep)
  rsync                                       # sweep-run --executor ssh --transfer (parallel --transferfile/--return)
  gnuplot-nox                                 # plots: the figures (plots/*.gp), docs' error-vs-time
  datamash                                    # means over seeds (scripts/validate.sh)
  ffmpeg                                      # Movie 1 (scripts/movie)
  slurm-wlm munge                             # the Slurm executor's one-node test cluster
  liblcm-java openjdk-17-jdk-headless         # lcm-spy and the project's types jar (lcm-gen -j)
  libjchart2d-java                            # lcm-spy's plots of numeric fields
  python3 python3-numpy                       # the Python reader (python/epi) and its test
  python3-pil                                 # test_view_live reads the frames' pixels
  python3-matplotlib                          # python/examples/plot_profile.py --out PNG
  libxml2-utils                               # xmllint: the VTK export's schema check
  libgtk-3-dev                                # view_node's window (optional: headless without)
  xvfb xdotool imagemagick xclip              # test_view_window: X server, keys, screenshot, text
  valgrind                                    # scripts/ab-mc: instructions per MC attempt (callgrind)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake_args=(-S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release)
[ -n "${CI:-}" ] && cmake_args+=(-DEPI_WERROR=ON)
cmake "${cmake_args[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"
echo "setup: built in $build"
