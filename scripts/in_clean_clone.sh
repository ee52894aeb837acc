#!/usr/bin/env bash
# Runs a command as a user who cloned the repository sees the project: in a copy of the tracked
# files in a temporary folder with nothing beside it (no ../shared), no LOCOID_DATA, and an empty
# $XDG_DATA_HOME, so that the search order of docs/data.md finds no real data.
#
# The binaries of BUILD_DIR (a build of this checkout) are reused, since a second build would add
# about 10 minutes to CI. They hold this checkout's paths (its sources, ../shared/data beside them,
# LOCOID_DATA_DIR), so the command runs in a private mount namespace (unshare) where the copy is
# mounted over this checkout, BUILD_DIR inside it, and an empty folder over ../shared: the build
# sees only the tracked files and no data, whatever it looks for. The copy keeps the files'
# modification times, so the build is up to date in it (scripts/build.sh does nothing).
#
# Usage: scripts/in_clean_clone.sh BUILD_DIR COMMAND [ARGS...]  (COMMAND runs in the copy's top
# folder; BUILD_DIR must be inside this checkout). Needs root or unprivileged user namespaces.
set -euo pipefail
die() {
  echo "in_clean_clone: $*" >&2
  exit 1
}
[[ $# -ge 2 ]] || die "usage: scripts/in_clean_clone.sh BUILD_DIR COMMAND [ARGS...]"
cd "$(dirname "$0")/.."
repo="$(pwd -P)"
build="$(cd "$1" 2>/dev/null && pwd -P)" || die "$1: no such build folder"
shift
[[ -f "$build/CMakeCache.txt" ]] || die "$build: not a build folder (no CMakeCache.txt)"
[[ "$build" == "$repo"/* ]] || die "$build: not inside $repo (the copy is mounted over it)"
command -v unshare >/dev/null || die "unshare not found (util-linux)"

scratch="$(mktemp -d "${TMPDIR:-/tmp}/locoid-clean-clone.XXXXXX")"
trap 'rm -rf "$scratch"' EXIT
copy="$scratch/clone/locoid"  # $scratch/clone holds nothing else: no ../shared beside it
mkdir -p "$copy" "$scratch/empty" "$scratch/xdg"
git ls-files -z | tar --null -T - -cf - | tar -C "$copy" -xpf -
mkdir -p "$copy/${build#"$repo"/}"

shared=""
[[ -d "$repo/../shared" ]] && shared="$(cd "$repo/../shared" && pwd -P)"
# In the namespace: BUILD_DIR into the copy, the copy (with it) over the checkout, the empty
# folder over ../shared. Private propagation: nothing of it is seen outside.
unshare --mount --propagation private bash -euo pipefail -c '
  repo="$1" build="$2" copy="$3" empty="$4" shared="$5"
  shift 5
  mount --bind "$build" "$copy/${build#"$repo"/}"
  [[ -z "$shared" ]] || mount --bind "$empty" "$shared"
  mount --rbind "$copy" "$repo"
  cd "$repo"
  exec "$@"
' in_clean_clone "$repo" "$build" "$copy" "$scratch/empty" "$shared" \
  env -u LOCOID_DATA XDG_DATA_HOME="$scratch/xdg" "$@"
