#!/usr/bin/env bash
# The Qt 6 build in a Debian unstable chroot: Qt 6, Qwt >= 6.2 built for Qt 6
# (libqwt-qt6-dev), and today's g++, CMake and Eigen, none of which Debian 12 has.
#
#   tools/qt6-chroot.sh prepare   makes the chroot unless it is there (debootstrap, then
#                                 the build's packages); .ci/run starts it early, in the
#                                 background, as it waits on the network more than the CPU
#   tools/qt6-chroot.sh all       builds everything in build-qt6/ with -Werror on Qt 6 and
#                                 runs the suite with IMUCAL_SKIP_HEAVY=1
#   tools/qt6-chroot.sh gui       the same for the GUI targets and the `gui` tests only
#
# The chroot is made once per machine in IMUCAL_QT6_CHROOT (/var/cache/imucal-ci/sid-qt6),
# outside the checkout, and reused; a changed package list below is installed into it.
# The checkout and, where it exists, ../shared/data are bind-mounted into it while the
# build runs, with /proc and /dev/pts. Needs root (debootstrap, chroot, mount).
set -euo pipefail

job=${1:-}
case "$job" in
  prepare|all|gui) ;;
  *) echo "usage: $0 prepare|all|gui" >&2; exit 2 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "qt6-chroot: needs root (debootstrap, chroot, mount)" >&2; exit 2; }

source_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
root=${IMUCAL_QT6_CHROOT:-/var/cache/imucal-ci/sid-qt6}
mirror=${IMUCAL_DEBIAN_MIRROR:-http://deb.debian.org/debian}
jobs=$(nproc)
packages=(cmake ninja-build g++ pkg-config libeigen3-dev libsqlite3-dev qt6-base-dev qt6-serialport-dev qt6-tools-dev
          qt6-l10n-tools qt6-tools-dev-tools qt6-qpa-plugins libqwt-qt6-dev poppler-utils
          fonts-wqy-microhei fonts-dejavu-core)
ready="$root/.imucal-packages"  # the package list last installed: the chroot is complete

# What is mounted inside the chroot, unmounted in reverse order on any exit.
mounted=()
cleanup() {
  local k
  for ((k = ${#mounted[@]} - 1; k >= 0; k--)); do
    umount "${mounted[k]}" || umount -l "${mounted[k]}" || echo "qt6-chroot: cannot unmount ${mounted[k]}" >&2
  done
  mounted=()
  # The mount points of the checkout and the data exist only while mounted, so that a
  # build without ../shared/data finds no empty folder in its place.
  rmdir "$root/imucal/shared/data" "$root/imucal/shared" "$root/imucal/src" "$root/imucal" 2>/dev/null || true
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
mount_into() {  # MOUNT_ARGS... TARGET
  local target=${*: -1}
  mkdir -p "$target"
  mount "$@"
  mounted+=("$target")
}
# Nothing may stay mounted in a folder that is about to be removed (a bind mount of the
# checkout would be removed with it).
refuse_if_mounted() {  # DIR
  if grep -q " $1[/ ]" /proc/mounts; then
    echo "qt6-chroot: something is still mounted under $1; unmount it first" >&2
    exit 1
  fi
}
in_chroot() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LANG=C.UTF-8 "$@"; }

prepare() {
  if [ -f "$ready" ] && [ "$(cat "$ready")" = "${packages[*]}" ]; then
    echo "qt6-chroot: reusing $root"
    return
  fi
  if [ ! -f "$ready" ]; then
    command -v debootstrap >/dev/null || {
      apt-get update -qq
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
    }
    refuse_if_mounted "$root"
    rm -rf "$root"  # a half-made chroot from an interrupted run
    mkdir -p "$(dirname "$root")"
    echo "qt6-chroot: debootstrap sid into $root from $mirror"
    debootstrap --variant=minbase sid "$root" "$mirror" >"$root.debootstrap.log" 2>&1 || {
      tail -20 "$root.debootstrap.log" >&2
      exit 1
    }
    # The mirror may serve a snapshot whose Release file has passed its Valid-Until date.
    echo 'Acquire::Check-Valid-Until "false";' >"$root/etc/apt/apt.conf.d/80imucal-valid-until"
  fi
  mount_into -t proc proc "$root/proc"
  mount_into --bind /dev/pts "$root/dev/pts"
  in_chroot apt-get update -qq
  in_chroot DEBIAN_FRONTEND=noninteractive apt-get install -y -qq -o Dpkg::Use-Pty=0 --no-install-recommends "${packages[@]}" >/dev/null
  in_chroot apt-get clean
  cleanup
  echo "${packages[*]}" >"$ready"
}

prepare
[ "$job" = prepare ] && exit 0

mount_into -t proc proc "$root/proc"
mount_into --bind /dev/pts "$root/dev/pts"  # pseudo-terminals: test_serial_source's port
mount_into --bind "$source_dir" "$root/imucal/src"
if [ -d "$source_dir/../shared/data" ]; then
  mount_into --bind -o ro "$source_dir/../shared/data" "$root/imucal/shared/data"
fi

targets=(--target all)
tests=()
if [ "$job" = gui ]; then
  targets=(--target tests/widgets/all tests/report/all tests/workbench/all)
  tests=(-L gui)
fi
echo "qt6-chroot: $(in_chroot dpkg-query -W -f='Qt ${Version}' qt6-base-dev), $(in_chroot dpkg-query -W -f='Qwt ${Version}' libqwt-qt6-dev)," \
     "$(in_chroot g++ --version | head -1), $(in_chroot cmake --version | head -1), $(in_chroot dpkg-query -W -f='Eigen ${Version}' libeigen3-dev)"
in_chroot cmake -S /imucal/src -B /imucal/src/build-qt6 -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DIMUCAL_QT_MAJOR=6 -DIMUCAL_WARNINGS_AS_ERRORS=ON | grep 'imucal:'
in_chroot cmake --build /imucal/src/build-qt6 --parallel "$jobs" "${targets[@]}"
set +e
in_chroot IMUCAL_SKIP_HEAVY=1 ctest --test-dir /imucal/src/build-qt6 --output-on-failure --parallel "$jobs" \
  "${tests[@]}" >"$source_dir/build-qt6/ctest.log" 2>&1
status=$?
set -e
cat "$source_dir/build-qt6/ctest.log"
summary=$(grep -E '^[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$source_dir/build-qt6/ctest.log" || true)
if [[ $summary =~ ([0-9]+)\ tests\ failed\ out\ of\ ([0-9]+) ]]; then
  echo "qt6: $((BASH_REMATCH[2] - BASH_REMATCH[1])) passed, ${BASH_REMATCH[1]} failed"
fi
exit "$status"
