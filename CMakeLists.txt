cmake_minimum_required(VERSION 3.25)
project(svogi VERSION 0.1.0 LANGUAGES CXX)

# svogi: sparse voxel octree global illumination (Crassin et al. 2011) with the dense
# 3D-texture method as the baseline. Layers: svogi_core (no GL) <- svogi_gpu <- tools.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are shared objects, so that an installed libsvogi_gpu finds its shaders and
# libsvogi_core its image-codec module beside themselves (core/library_location.hpp); installed
# binaries find the libraries relative to their own folder.
include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN" "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

option(SVOGI_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SVOGI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SVOGI_BUILD_TESTS "Build the GoogleTest suites" ON)
option(SVOGI_PYTHON "Build the Python module svogi (pybind11; docs/python.md)" ON)

# Compiler flags for the project's own targets only (third-party headers are SYSTEM).
# svogi_warnings_only: the warnings; svogi_warnings: the warnings and, with SVOGI_SANITIZE, the
# sanitizers (every target but svogi_validation, see validation/CMakeLists.txt).
add_library(svogi_warnings_only INTERFACE)
target_compile_options(svogi_warnings_only INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                     -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)
if(SVOGI_WARNINGS_AS_ERRORS)
    target_compile_options(svogi_warnings_only INTERFACE -Werror)
endif()
add_library(svogi_warnings INTERFACE)
target_link_libraries(svogi_warnings INTERFACE svogi_warnings_only)
if(SVOGI_SANITIZE)
    target_compile_options(svogi_warnings INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(svogi_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO through pkg-config, not its CMake package: Debian 12's OpenImageIOTargets.cmake
# names the command-line tools of openimageio-tools (a package libopenimageio-dev neither
# depends on nor recommends) and refuses to load without them; it also pulls in Imath's CMake
# package, which warns about the absent Python binding. The .pc file names just the library.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# stb_image_write encodes output PNGs (libstb-dev, already needed by tinygltf).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 REQUIRED)
# Linked only by the validation and export targets (steps 4 and later). Required by default,
# so that a missing package stops the configure instead of silently dropping `validate`,
# `export` and their tests; -DSVOGI_VALIDATION=OFF builds without them on purpose.
option(SVOGI_VALIDATION "Build svogi validate/export and their tests (needs CGAL and OpenVDB)" ON)
if(SVOGI_VALIDATION)
    set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
    find_package(CGAL REQUIRED)
    # OpenVDB needs only Imath::Imath (its half type). Imath's own CMake package also declares
    # the Python binding of python3-imath and prints a "file does not exist" notice without it,
    # so the target comes from Imath's pkg-config file and that package is not searched.
    pkg_check_modules(IMATH REQUIRED IMPORTED_TARGET Imath)
    add_library(Imath::Imath INTERFACE IMPORTED)
    target_link_libraries(Imath::Imath INTERFACE PkgConfig::IMATH)
    set(CMAKE_DISABLE_FIND_PACKAGE_Imath TRUE)
    list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
    find_package(OpenVDB REQUIRED)
endif()

# Shader sources are read at run time from this folder (overridable with SVOGI_SHADER_DIR).
set(SVOGI_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")

include(cmake/svogi_precompiled_headers.cmake)
add_subdirectory(core)
add_subdirectory(gpu)
# validation/ before tools/ and tests/: the validate and export commands and the validation
# tests link it, and exist only when it does.
if(SVOGI_VALIDATION)
    add_subdirectory(validation)
endif()
add_subdirectory(tools)
if(SVOGI_PYTHON)
    add_subdirectory(python)
endif()
if(SVOGI_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
# The loaders' fuzz harnesses (tests/fuzz, scripts/fuzz.sh): only with the `fuzz` preset.
option(SVOGI_FUZZ "Build the libFuzzer harnesses of the scene loaders (needs clang)" OFF)
if(SVOGI_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
# cmake --install: the libraries, headers, shaders and svogiConfig.cmake (docs/library.md).
include(cmake/svogi_install.cmake)
