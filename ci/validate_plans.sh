#!/usr/bin/env bash
# Validate plans in CI: one JUnit testcase per plan (mapfkc-junit.xml), the
# job failing only on the violation classes FAIL_ON names. Arguments: the
# plans (default: plans/*.json). On a fresh Debian 12 runner it first gets
# mapfkc: MAPFKC (a binary), else `mapfkc` on PATH, else MAPFKC_DEB (a .deb
# made by `cpack -G DEB`), else it builds MAPFKC_SRC (a mapfkc checkout,
# e.g. a git submodule) with Debian's packages.
set -euo pipefail
FAIL_ON=${FAIL_ON:-contact,limit,consistency}
JUNIT=${JUNIT:-mapfkc-junit.xml}
SUDO=$([ "$(id -u)" = 0 ] || echo sudo)
if [ -z "${MAPFKC:-}" ]; then
  if command -v mapfkc >/dev/null; then
    MAPFKC=mapfkc
  elif [ -n "${MAPFKC_DEB:-}" ]; then
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "./${MAPFKC_DEB#./}"
    MAPFKC=mapfkc
  else
    src=${MAPFKC_SRC:?give MAPFKC, MAPFKC_DEB or MAPFKC_SRC}
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq g++ cmake make pkg-config \
      libopencv-dev libosmesa6-dev nlohmann-json3-dev libcli11-dev doctest-dev \
      libyaml-cpp-dev libpugixml-dev
    cmake -S "$src" -B "$src/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
    cmake --build "$src/build" -j"$(nproc)" --target mapfkc >/dev/null
    MAPFKC=$src/build/mapfkc
  fi
fi
if [ "$#" -eq 0 ]; then set -- plans/*.json; fi
# Exit 1: a plan has a violation of a FAIL_ON class; 2: a plan cannot be read.
"$MAPFKC" validate "$@" --junit "$JUNIT" --fail-on "$FAIL_ON"
