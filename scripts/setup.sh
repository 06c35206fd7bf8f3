#!/usr/bin/env bash
# Installs what svogi needs on Debian 12 (idempotent: apt-get runs only when a package is
# missing) and unpacks the test meshes of Debian's libcgal-demo into data/meshes/.
# Sourced by demo.sh and test.sh; run as root (or with sudo available).
set -euo pipefail

# docs/setup.md's "What the set-up installs" table says why each package is here. Installed with
# --no-install-recommends: whatever the build reads must come from a package named here or
# from one of their Depends, which .ci/run checks in a fresh Debian root.
SVOGI_PACKAGES=(
    build-essential cmake ninja-build pkg-config git ca-certificates
    libglm-dev libglfw3-dev libegl-dev libgl-dev libepoxy-dev
    libtinygltf-dev libstb-dev nlohmann-json3-dev libopenimageio-dev
    libcli11-dev libspdlog-dev libfmt-dev libgtest-dev libgmock-dev
    libopenvdb-dev libtbb-dev libboost-iostreams-dev libcgal-dev libcgal-demo
    libegl-mesa0 libgl1-mesa-dri libglx-mesa0 clang-format
    libimgui-dev xvfb
    pybind11-dev python3-pybind11 python3-dev
    parallel
)

svogi_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

svogi_missing_packages() {
    local p
    for p in "${SVOGI_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' ||
            echo "$p"
    done
}

svogi_install_packages() {
    local missing
    missing="$(svogi_missing_packages | tr '\n' ' ')"
    if [ -n "${missing// /}" ]; then
        echo "svogi setup: installing ${missing}"
        local sudo=""
        [ "$(id -u)" -eq 0 ] || sudo="sudo"
        $sudo apt-get update -q
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends $missing
    fi
}

# The Stanford bunny and the other CGAL test meshes (data/meshes/*.off, git-ignored).
svogi_unpack_meshes() {
    local archive=/usr/share/doc/libcgal-dev/data.tar.gz mesh missing=()
    for mesh in bunny00 armadillo fandisk knot1 cube-shuffled elephant-with-holes; do
        [ -f "$svogi_root/data/meshes/$mesh.off" ] || missing+=("data/meshes/$mesh.off")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        mkdir -p "$svogi_root/data"
        tar -xzf "$archive" -C "$svogi_root" "${missing[@]}"
    fi
}

# The Python tools (tools/*.py: the bench plots, the path-traced reference and the error
# against it; tests/reference) run in a virtual environment, .venv (git-ignored), with packages
# from PyPI; test.sh and bench.sh call this. python3-venv brings python3 and ensurepip;
# libllvm19 is what Mitsuba's llvm_ad_rgb variant needs (Dr.Jit aborts on the system's LLVM 15;
# without it the reference falls back to scalar_rgb, about 2.7x slower). Each entry is
# "PIP-SPEC:IMPORT-NAME". numpy and pytest serve the Python module's tests (tests/python),
# jsonschema the reports' schema check (scripts/check_report_schemas.py).
SVOGI_PYTHON_PACKAGES=(matplotlib:matplotlib mitsuba==3.9.1:mitsuba flip-evaluator:flip_evaluator
                       scikit-image:skimage numpy:numpy pytest:pytest jsonschema:jsonschema)
svogi_install_python_tools() {
    local -a SVOGI_PACKAGES=(python3-venv libllvm19)  # this call only: the list above is installed already
    svogi_install_packages
    if [ ! -x "$svogi_root/.venv/bin/python" ]; then
        python3 -m venv "$svogi_root/.venv"
    fi
    local entry missing=()
    for entry in "${SVOGI_PYTHON_PACKAGES[@]}"; do
        "$svogi_root/.venv/bin/python" -c "import ${entry#*:}" 2>/dev/null || missing+=("${entry%%:*}")
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "svogi setup: installing into .venv: ${missing[*]}"
        "$svogi_root/.venv/bin/pip" install -q "${missing[@]}"
    fi
    # `import svogi` in the .venv: the release build's module (docs/python.md). A run that
    # sets PYTHONPATH (the tests, another preset) comes first.
    local site
    site="$("$svogi_root/.venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
    echo "$svogi_root/build/release/python" > "$site/svogi-build.pth"
}

svogi_install_packages
svogi_unpack_meshes
