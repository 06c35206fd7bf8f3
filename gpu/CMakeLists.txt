# svogi_gpu: OpenGL 4.5 core through libepoxy, one class per pipeline stage. Links core; core
# never links it. The folders show the pipeline (docs/architecture.md):
#   platform/  the GL platform: contexts (EGL headless, GLFW windowed), RAII objects, shader
#              programs, timers, debug output, device info, dispatch helpers
#   dense/     the dense volume and its stages (voxelize, inject_light, mip_filter; solid
#              voxelization for validation)
#   octree/    the octree and its stages (voxel fragment list, build, leaves, links, inject,
#              filter)
#   frame/     what both volumes share in a frame (scene upload, shadow maps, G-buffer, cone
#              tracing, camera) and RenderPipeline, which sequences either volume's stages
file(GLOB_RECURSE SVOGI_GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(svogi_gpu ${SVOGI_GPU_SOURCES})
add_library(svogi::gpu ALIAS svogi_gpu)
target_link_libraries(svogi_gpu PUBLIC svogi_core PkgConfig::EPOXY PkgConfig::EGL glfw
                                PRIVATE svogi_warnings)
target_compile_definitions(svogi_gpu PUBLIC SVOGI_SHADER_DIR="${SVOGI_SHADER_DIR}")
