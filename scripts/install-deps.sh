#!/bin/sh
# Installs the Debian packages pathrail needs, if any are missing (apt-get as root, or via sudo).
# Used by `make demo` and `make test`; safe to run again (it does nothing when all are present).
set -eu

PACKAGES="cmake make g++ ninja-build libglm-dev libtinygltf-dev nlohmann-json3-dev doctest-dev libbenchmark-dev"
# Extras for the further checks (clang: a second compiler and, later, the fuzzers).
EXTRA_PACKAGES="${PATHRAIL_EXTRA_PACKAGES:-clang}"

missing=""
for p in $PACKAGES $EXTRA_PACKAGES; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing="$missing $p"
  fi
done

if [ -z "$missing" ]; then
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
