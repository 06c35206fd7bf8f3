#!/usr/bin/env bash
# Runs one command of the README's set-up in a fresh Debian 12 root, so that a package that is
# on this machine only by accident (installed by hand, or as a Recommends of another one) fails
# here instead of on a new user's machine. The root is a minimal bookworm (mmdebstrap, variant
# apt, this host's apt sources) with git and ca-certificates only; it gets a clone of the
# committed HEAD (not the working tree) and a copy of ../shared, then runs the command as root
# with an empty environment (but PIP_CERT, the system's CA bundle, which also holds the host's
# local CAs: see below). Its output streams here, so ctest's summary is CI's last word.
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

cleanup() {
    umount "$root/proc" 2>/dev/null || true
    umount "$root/dev" 2>/dev/null || true
    if [ "${SVOGI_FRESH_ROOT_KEEP:-0}" != 1 ]; then rm -rf "$work"; else rm -rf "$root"; fi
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
rm -rf "$root"
cp -a "$base" "$root"
mkdir -p "$root/src"
git clone -q "$project" "$root/src/project"
[ -d "$shared" ] && cp -r "$shared" "$root/src/shared"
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

t1=$(date +%s)
set +e
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
    PIP_CERT=/etc/ssl/certs/ca-certificates.crt \
    /bin/bash -c 'cd /src/project && "$@"' fresh-root "$@"
rc=$?
set -e
echo "fresh root: '$*' exited $rc after $(( $(date +%s) - t1 )) s"
exit $rc
