#!/usr/bin/env bash
# Installs the Debian 12 packages SplinePost builds and tests with, when any is missing.
# Runs apt-get as root (directly, or through sudo when not root). Safe to run repeatedly.
# linuxcnc-uspace brings rs274, LinuxCNC's standalone interpreter, which the tests use as a real
# client of the linuxcnc export (installed without its recommends), and LinuxCNC itself, which
# a test runs our exports on (with python3-numpy for the harness in ../shared/tools/linuxcnc). Xvfb with Mesa's software
# OpenGL runs the GUI tests and the screenshot without a display or GPU; the WenQuanYi font
# shows the Chinese translation. The packaging checks use desktop-file-validate, appstreamcli,
# lintian and rsvg-convert (icons); clang with its runtime builds the fuzzers and sanitizers.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  qtbase5-dev libqt5charts5-dev qttools5-dev qttools5-dev-tools
  libeigen3-dev libassimp-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  linuxcnc-uspace python3-numpy
  xvfb xauth libgl1-mesa-dri fonts-wqy-microhei
  desktop-file-utils appstream lintian librsvg2-bin dpkg-dev file
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-build-deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then
  run=()
elif command -v sudo >/dev/null 2>&1; then
  run=(sudo)
else
  echo "install-build-deps: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${run[@]}" apt-get update -qq
"${run[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
