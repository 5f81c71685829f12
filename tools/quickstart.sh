#!/usr/bin/env bash
# The README's two commands: installs what the build needs (Debian 12), builds, then
#   run   opens the workbench on the built-in simulated IMU (headless without a display)
#   test  runs the test suite through ctest
# Build folder: build/ (override with IMUCAL_BUILD_DIR). CI=true turns warnings into errors.
# IMUCAL_EXTRA_PACKAGES: more Debian packages to install with the build's (.ci/run's).
set -euo pipefail

job=${1:-}
case "$job" in
  run|test) ;;
  *) echo "usage: $0 run|test" >&2; exit 2 ;;
esac

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${IMUCAL_BUILD_DIR:-$source_dir/build}

packages=(cmake ninja-build g++ pkg-config libeigen3-dev libsqlite3-dev qtbase5-dev libqwt-qt5-dev libqt5serialport5-dev
          qttools5-dev qttools5-dev-tools poppler-utils fonts-wqy-microhei ${IMUCAL_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "quickstart: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
cmake -S "$source_dir" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DIMUCAL_WARNINGS_AS_ERRORS="$werror" >/dev/null
if [ "$job" = test ]; then
  cmake --build "$build_dir" --parallel "$(nproc)"
  status=0
  ctest --test-dir "$build_dir" --output-on-failure --parallel "$(nproc)" || status=$?
  # The tests of the real recordings skip where ../shared/data is not beside the checkout.
  skipped=$(grep -h 'shared data missing' "$build_dir/Testing/Temporary/LastTest.log" | sed 's/^SKIP *: */  /' || true)
  if [ -n "$skipped" ]; then
    echo "quickstart: skipped without the real recordings (README, \"Real recordings\"):"
    echo "$skipped"
  fi
  exit "$status"
fi
cmake --build "$build_dir" --parallel "$(nproc)" --target imucal-workbench

# Main job: the workbench window on the simulated default session (paper Table 1 preset).
# Without a display, the same session headless: it writes the session folder
# build/session/ (spec.json, plan.json, imu.csv, truth.json, result.json, report.pdf) and
# prints the estimates beside the truth.
workbench="$build_dir/app/workbench/imucal-workbench"
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  rm -rf "$build_dir/session"
  exec "$workbench" --headless --out "$build_dir/session"
fi
exec "$workbench"
