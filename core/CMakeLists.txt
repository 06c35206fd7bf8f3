# svogi_core: scene model, loaders, voxel-grid math, images and metrics, reports. No OpenGL:
# this target links nothing GL, and no file here includes gpu/. Its folders
# (docs/architecture.md): scene/ (the scene model and what is computed from it), io/ (loaders,
# images, the Mitsuba export), grid/ (voxel-grid math), reference/ (the CPU references of the GPU
# stages), compare/ (metrics of images and voxel sets), viewer/ (the viewer's camera and
# scripts); errors, messages, outputs and the stage plan at the top.
file(GLOB_RECURSE SVOGI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The OpenImageIO codecs are a module of their own (below).
list(FILTER SVOGI_CORE_SOURCES EXCLUDE REGEX "/io/image_codecs/")
add_library(svogi_core SHARED ${SVOGI_CORE_SOURCES})
add_library(svogi::core ALIAS svogi_core)
set_target_properties(svogi_core PROPERTIES EXPORT_NAME core VERSION ${PROJECT_VERSION}
                                            SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Installed: include/svogi and include (cmake/svogi_install.cmake).
target_include_directories(svogi_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(svogi_core
    PUBLIC glm::glm fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json
    PRIVATE svogi_warnings TinyGLTF::TinyGLTF PkgConfig::STB ${CMAKE_DL_LIBS})
svogi_precompile_headers(svogi_core <spdlog/spdlog.h> <tiny_gltf.h>)
# A library built with the sanitizers needs their run-time in every program that links it,
# installed consumers included.
if(SVOGI_SANITIZE)
    target_link_options(svogi_core INTERFACE -fsanitize=address,undefined)
endif()

# OpenImageIO as a module that svogi_core opens on first use (core/io/image_codecs.hpp): linked
# directly, its ~240 libraries cost every command 0.27 s at start-up. Built beside
# libsvogi_core, where the loader looks first; the build path is the fallback.
add_library(svogi_image_codecs MODULE io/image_codecs/oiio_image_codecs.cpp)
target_include_directories(svogi_image_codecs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(svogi_image_codecs PRIVATE svogi_warnings PkgConfig::OIIO)
set_target_properties(svogi_image_codecs PROPERTIES LIBRARY_OUTPUT_DIRECTORY
    ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(svogi_core svogi_image_codecs)
target_compile_definitions(svogi_core
    PRIVATE SVOGI_IMAGE_CODECS_BUILT_PATH="$<TARGET_FILE:svogi_image_codecs>")
