#!/bin/sh
# Installs the Debian packages pathrail needs, if any are missing (apt-get as root, or via sudo).
# Used by `make demo` and `make test`; safe to run again (it does nothing when all are present).
set -eu

PACKAGES="cmake make g++ ninja-build libglm-dev libtinygltf-dev nlohmann-json3-dev doctest-dev libbenchmark-dev"
# Extras for the further checks (clang: a second compiler and, later, the fuzzers).
EXTRA_PACKAGES="${PATHRAIL_EXTRA_PACKAGES:-clang}"

# The glTF export test runs the Khronos glTF validator (npm package gltf-validator) with Node.js; it
# is installed locally into build/node/ (ignored by git) when Node.js is present. Without Node.js
# the test skips with a message. PATHRAIL_NO_VALIDATOR=1 skips this step.
VALIDATOR_VERSION="2.0.0-dev.3.10"
VALIDATOR_DIR="$(cd "$(dirname "$0")/.." && pwd)/build/node"
install_validator() {
  [ "${PATHRAIL_NO_VALIDATOR:-0}" = "1" ] && return 0
  command -v node >/dev/null 2>&1 || { echo "install-deps: Node.js not found; the glTF validator test will skip"; return 0; }
  [ -f "$VALIDATOR_DIR/node_modules/gltf-validator/package.json" ] && return 0
  echo "install-deps: installing the Khronos glTF validator (npm gltf-validator@$VALIDATOR_VERSION) into $VALIDATOR_DIR"
  mkdir -p "$VALIDATOR_DIR"
  # A failed install does not stop the set-up: the validator test then reports the missing tool.
  npm install --prefix "$VALIDATOR_DIR" --no-audit --no-fund --silent "gltf-validator@$VALIDATOR_VERSION" ||
    echo "install-deps: warning: could not install gltf-validator; the glTF validator test will fail" >&2
}

missing=""
if command -v node >/dev/null 2>&1 && ! command -v npm >/dev/null 2>&1; then
  EXTRA_PACKAGES="$EXTRA_PACKAGES npm"
fi
for p in $PACKAGES $EXTRA_PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
  install_validator
  exit 0
fi

echo "install-deps: installing:$missing"
if [ "$(id -u)" -eq 0 ]; then
  SUDO=""
elif command -v sudo >/dev/null 2>&1; then
  SUDO="sudo"
else
  echo "install-deps: missing packages:$missing; run as root or install sudo" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
install_validator
