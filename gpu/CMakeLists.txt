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
add_library(svogi_gpu SHARED ${SVOGI_GPU_SOURCES})
add_library(svogi::gpu ALIAS svogi_gpu)
set_target_properties(svogi_gpu PROPERTIES EXPORT_NAME gpu VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The headers include epoxy's GL; EGL and GLFW stay inside the contexts' sources.
target_link_libraries(svogi_gpu PUBLIC svogi_core PkgConfig::EPOXY
                                PRIVATE PkgConfig::EGL glfw svogi_warnings)
svogi_precompile_headers(svogi_gpu <epoxy/gl.h> <spdlog/spdlog.h>)
# The shaders: the source tree's folder in the build tree; an installed library reads those
# installed at this path from its own folder (shaderDirectory(), gpu/platform/shader_program.hpp).
file(RELATIVE_PATH SVOGI_SHADER_DIR_FROM_LIBRARY /prefix/${CMAKE_INSTALL_LIBDIR}
     /prefix/${CMAKE_INSTALL_DATADIR}/svogi/shaders)
target_compile_definitions(svogi_gpu PRIVATE SVOGI_SHADER_DIR="${SVOGI_SHADER_DIR}"
                                             SVOGI_SHADER_DIR_FROM_LIBRARY="${SVOGI_SHADER_DIR_FROM_LIBRARY}")
