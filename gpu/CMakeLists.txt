# svogi_gpu: OpenGL 4.5 core through libepoxy, one class per pipeline stage. Links core; core
# never links it. The folders are layers, each including only those below it
# (docs/architecture.md, scripts/check_layers.py):
#   platform/  the GL platform: contexts (EGL headless, GLFW windowed), RAII objects, shader
#              programs, timers, debug output, device info, dispatch helpers
#   scene/     the scene on the GPU, its shadow maps, the G-buffer, camera matrices
#   voxelize/  the voxelizers (rasterizer, compute, solid) and the voxel textures they write
#   volume/    what every volume shares: the FrameVolume interface, the cone settings, the
#              sampling helpers, the voxels' lighting, the grid's placement
#   dense/     the dense volume and its stages (inject_light, mip_filter, voxel_bounce)
#   octree/    the octree and its stages (fragment list, build, leaves, cells, inject, filter,
#              voxel_bounce)
#   frame/     the frame over any volume: options, plan, cone trace, gather filter, present,
#              RenderPipeline
file(GLOB_RECURSE SVOGI_GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(svogi_gpu ${SVOGI_GPU_SOURCES})
add_library(svogi::gpu ALIAS svogi_gpu)
target_link_libraries(svogi_gpu PUBLIC svogi_core PkgConfig::EPOXY PkgConfig::EGL glfw
                                PRIVATE svogi_warnings)
target_compile_definitions(svogi_gpu PUBLIC SVOGI_SHADER_DIR="${SVOGI_SHADER_DIR}")
