#!/usr/bin/env bash
# Installs every build, test and runtime dependency of LTLCodeGen from Debian bookworm.
# Shared by the README, .ci/run and the Dockerfile, so a fresh machine needs nothing else.
#   deploy/install-deps.sh            build + test dependencies (developer machine, CI)
#   deploy/install-deps.sh --runtime  shared libraries only (slim runtime image)
set -euo pipefail

runtime_only=0
[[ "${1:-}" == "--runtime" ]] && runtime_only=1

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

runtime_packages=(
  ca-certificates
  libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623
  liboctomap1.9 libcurl4 libprometheus-cpp-core1.0 libprometheus-cpp-pull1.0
  libyaml-cpp0.7 libcpp-httplib0.11 zlib1g
)
build_packages=(
  build-essential cmake ninja-build pkg-config git
  libgrpc++-dev libgrpc-dev protobuf-compiler protobuf-compiler-grpc libprotobuf-dev grpc-proto
  libabsl-dev libeigen3-dev liboctomap-dev libcurl4-openssl-dev
  prometheus-cpp-dev nlohmann-json3-dev libyaml-cpp-dev zlib1g-dev libcpp-httplib-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  clang libclang-rt-14-dev clang-format
  python3 curl
)

if [[ $runtime_only -eq 1 ]]; then
  packages=("${runtime_packages[@]}")
else
  packages=("${runtime_packages[@]}" "${build_packages[@]}")
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
