#!/usr/bin/env bash
# Runs one command of the README's set-up in a fresh Debian 12 root, so that a package that is
# on this machine only by accident (installed by hand, or as a Recommends of another one) fails
# here instead of on a new user's machine. The root is a minimal bookworm (mmdebstrap, variant
# apt, this host's apt sources) with git and ca-certificates only; it gets a clone of the
# committed HEAD (not the working tree) and a copy of ../shared (the Sponza scenes some tests
# read), then runs the command as root with an empty environment but for CI=true (a test whose
# data is missing then fails instead of skipping: tests/test_meshes.hpp), PIP_CERT (the system's
# CA bundle, which also holds the host's local CAs: see below) and the host's proxy variables,
# where set. Its output streams here, so ctest's summary is CI's last word.
#
# Usage (from the project's root): bash .ci/fresh_root.sh COMMAND [ARGS...]
#   e.g. bash .ci/fresh_root.sh bash scripts/test.sh
# Environment: SVOGI_FRESH_ROOT_DIR (default ${TMPDIR:-/tmp}/svogi-fresh-root) holds the root;
# SVOGI_FRESH_ROOT_KEEP=1 keeps the bootstrapped base there for the next run (the root itself
# is always made anew from it).
set -euo pipefail

project=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
shared="$project/../shared"
work=${SVOGI_FRESH_ROOT_DIR:-${TMPDIR:-/tmp}/svogi-fresh-root}
base=$work/base
root=$work/root
[ $# -gt 0 ] || { echo "usage: $0 COMMAND [ARGS...]" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "fresh root: needs root (mmdebstrap, mount, chroot)" >&2; exit 2; }

if ! command -v mmdebstrap >/dev/null; then
    echo "fresh root: installing mmdebstrap"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap
fi

sources=$(ls /etc/apt/sources.list.d/*.sources 2>/dev/null | head -n1 || true)
[ -n "$sources" ] || sources=/etc/apt/sources.list

# Unmounts the host's /proc and /dev from the root (lazily where they are busy). A root that
# still has one mounted is never deleted: rm would go on into the host's /dev. Run before the
# root is made too, for what a killed run left behind.
release_root() {
    local m
    for m in "$root/proc" "$root/dev"; do
        if mountpoint -q "$m" 2>/dev/null; then umount "$m" 2>/dev/null || umount -l "$m" || true; fi
    done
    for m in "$root/proc" "$root/dev"; do
        if mountpoint -q "$m" 2>/dev/null; then
            echo "fresh root: $m is still mounted: leaving $work as it is" >&2
            return 1
        fi
    done
}

cleanup() {
    release_root || return 0
    if [ "${SVOGI_FRESH_ROOT_KEEP:-0}" != 1 ]; then
        rm -rf --one-file-system "$work"
    else
        rm -rf --one-file-system "$root"
    fi
}
trap cleanup EXIT

t0=$(date +%s)
if [ ! -f "$base/.bootstrapped" ]; then
    rm -rf "$base"
    mkdir -p "$work"
    echo "fresh root: bootstrapping Debian 12 (bookworm) in $base"
    mmdebstrap --quiet --variant=apt --include=git,ca-certificates bookworm "$base" "$sources"
    touch "$base/.bootstrapped"
fi
release_root || exit 1
rm -rf --one-file-system "$root"
cp -a "$base" "$root"
mkdir -p "$root/src"
git clone -q "$project" "$root/src/project"
if [ -d "$shared" ]; then
    cp -r "$shared" "$root/src/shared"
else
    echo "fresh root: no $shared: the tests of its scenes will fail (CI=true)" >&2
fi
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
# The host's network, like its resolver: where it reaches the internet through a proxy that
# signs TLS with its own CA (as on this project's machines), the root trusts the same local
# CAs, or pip cannot fetch the Python tools from PyPI. Debian's own bundle is left as it is.
if compgen -G "/usr/local/share/ca-certificates/*.crt" >/dev/null; then
    mkdir -p "$root/usr/local/share/ca-certificates"
    cp /usr/local/share/ca-certificates/*.crt "$root/usr/local/share/ca-certificates/"
    chroot "$root" /usr/sbin/update-ca-certificates >/dev/null
fi
mount --bind /proc "$root/proc"
mount --bind /dev "$root/dev"
echo "fresh root: ready in $(( $(date +%s) - t0 )) s; running: $*"

environment=(HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 CI=true
             PIP_CERT=/etc/ssl/certs/ca-certificates.crt)
for v in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY; do
    [ -z "${!v:-}" ] || environment+=("$v=${!v}")
done

t1=$(date +%s)
set +e
chroot "$root" /usr/bin/env -i "${environment[@]}" \
    /bin/bash -c 'cd /src/project && "$@"' fresh-root "$@"
rc=$?
set -e
echo "fresh root: '$*' exited $rc after $(( $(date +%s) - t1 )) s"
exit $rc
