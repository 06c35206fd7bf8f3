#!/usr/bin/env bash
# The installed package, as a consumer meets it (docs/library.md): install this build to a fresh
# prefix, configure examples/ against that prefix alone with find_package(svogi), build it, run
# it on a glTF scene, and check that
#   - it wrote its EXR and printed the stage times,
#   - the installed libsvogi_gpu read the installed shaders, not the source tree's,
#   - the package's version file refuses a version it is not compatible with.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR CXX_COMPILER SCENE
set -euo pipefail
build=$1 source=$2 cxx=$3 scene=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix

fail() { echo "install_test: FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log" || {
    cat "$work/install.log"; fail "cmake --install $build failed"; }
for f in lib/cmake/svogi/svogiConfig.cmake lib/cmake/svogi/svogiConfigVersion.cmake \
         include/svogi/gpu/frame/render_pipeline.hpp include/svogi/shaders/shared/bindings.h \
         share/svogi/shaders/cone_trace.comp.glsl bin/svogi; do
    [ -e "$prefix/$f" ] || fail "the install has no $f"
done
[ ! -e "$prefix/share/svogi/shaders/test" ] || fail "the install holds the tests' own kernels"

# Only the prefix: CMAKE_FIND_USE_PACKAGE_REGISTRY off, and no path into the build tree.
cmake -S "$source/examples" -B "$work/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF > "$work/configure.log" 2>&1 || {
    cat "$work/configure.log"; fail "examples/ did not configure against $prefix"; }
grep -q "svogi_DIR:PATH=$prefix/lib/cmake/svogi" "$work/examples/CMakeCache.txt" ||
    fail "find_package(svogi) did not take the package from $prefix"
cmake --build "$work/examples" > "$work/build.log" 2>&1 || {
    cat "$work/build.log"; fail "examples/ did not build against $prefix"; }

# Not the source tree: with SVOGI_SHADER_DIR unset, the shaders come from the prefix.
(cd "$work" && env -u SVOGI_SHADER_DIR ./examples/render_gi "$scene" "$work/gi.exr" 32 48x32) \
    > "$work/run.log" 2>&1 || { cat "$work/run.log"; fail "render_gi failed"; }
cat "$work/run.log"
grep -qx "shaders: $prefix/share/svogi/shaders" "$work/run.log" ||
    fail "the installed library did not read the installed shaders"
grep -q "cone_trace" "$work/run.log" || fail "no stage times printed"
[ -s "$work/gi.exr" ] || fail "no EXR written"

# 0.x: another minor version is refused.
mkdir -p "$work/newer"
cat > "$work/newer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.25)
project(wants_newer LANGUAGES CXX)
find_package(svogi 0.99 REQUIRED)
CMAKE
if cmake -S "$work/newer" -B "$work/newer/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
         -DCMAKE_CXX_COMPILER="$cxx" > "$work/newer.log" 2>&1; then
    fail "find_package(svogi 0.99) accepted version $(grep -o 'PACKAGE_VERSION "[^"]*"' \
        "$prefix/lib/cmake/svogi/svogiConfigVersion.cmake")"
fi
echo "install_test: OK (prefix $prefix)"
