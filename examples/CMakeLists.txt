# A program of its own that uses the installed svogi package (docs/library.md):
#   cmake -S examples -B build/examples -DCMAKE_PREFIX_PATH=/where/svogi/is/installed
#   cmake --build build/examples && build/examples/render_gi scene.gltf out.exr
# It is built against the install, not svogi's build tree (tests/package/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(svogi_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(svogi 0.1 REQUIRED)

add_executable(render_gi render_gi.cpp)
target_link_libraries(render_gi PRIVATE svogi::gpu)
