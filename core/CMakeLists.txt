# svogi_core: scene model, loaders, voxel-grid math, images and metrics, reports. No OpenGL:
# this target links nothing GL, and no file here includes gpu/.
file(GLOB SVOGI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(svogi_core ${SVOGI_CORE_SOURCES})
add_library(svogi::core ALIAS svogi_core)
target_include_directories(svogi_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(svogi_core
    PUBLIC glm::glm fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json
    PRIVATE svogi_warnings TinyGLTF::TinyGLTF PkgConfig::OIIO)
