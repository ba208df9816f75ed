#!/usr/bin/env bash
# Installs the Debian packages contextslam builds and tests with, only those that are missing.
# Used by `make demo`, `make test` and CI; it installs nothing but Debian packages.
# Extra package names given as arguments are installed too (CI: clang-format).
set -euo pipefail

packages=(
  cmake make g++ pkg-config
  libeigen3-dev libceres-dev libsuitesparse-dev libopencv-dev libompl-dev
  zlib1g-dev libpng-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # ROS 1 bags: storage (bz2 and lz4 chunks come with it: libbz2-dev, libroslz4-dev) and the
  # headers of the messages read and written.
  librosbag-storage-dev libroscpp-core-dev libsensor-msgs-dev libnav-msgs-dev libtf2-msgs-dev
  libgeometry-msgs-dev libstd-msgs-dev libbz2-dev libroslz4-dev
  # Perception: OCR with its English model, AprilTags, and the fonts the test signs are drawn in.
  libtesseract-dev libleptonica-dev tesseract-ocr-eng libapriltag-dev libopencv-contrib-dev
  fonts-dejavu-core fonts-liberation fonts-freefont-ttf
  "$@"
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
