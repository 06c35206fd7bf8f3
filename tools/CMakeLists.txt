# svogi_viewer: the interactive viewer of svogi view (tools/viewer/): a session of render
# pipelines driven by input commands (view_session: headless, tested on EGL), its window,
# input and ImGui panel. ImGui comes from Debian's libimgui-dev, a static library with the
# GLFW and OpenGL 3 back ends (pkg-config imgui).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB SVOGI_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
add_library(svogi_viewer STATIC ${SVOGI_VIEWER_SOURCES})
target_link_libraries(svogi_viewer PUBLIC svogi_core svogi_gpu
                                   PRIVATE PkgConfig::IMGUI glfw ${CMAKE_DL_LIBS} svogi_warnings)
target_include_directories(svogi_viewer SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})

# The svogi program: one executable, one function per subcommand (tools/cmd_*.cpp). The
# commands that need CGAL or OpenVDB (validate, export: tools/validation/) are built only when
# svogi_validation is; main() registers them under SVOGI_HAVE_VALIDATION.
file(GLOB SVOGI_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(svogi ${SVOGI_TOOL_SOURCES})
target_link_libraries(svogi PRIVATE svogi_core svogi_gpu svogi_viewer CLI11::CLI11 svogi_warnings)
svogi_precompile_headers(svogi <epoxy/gl.h> <spdlog/spdlog.h> <CLI/CLI.hpp>)
# svogi bench records the commit (git describe in the source folder) and finds the default
# scenes (data/meshes, ../shared/scenes/sponza) from here.
target_compile_definitions(svogi PRIVATE SVOGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET svogi_validation)
    # svogi_voxelizer_validation: the GPU voxelizer's voxels, downloaded, and their comparison
    # with the references (tools/validation/gpu_voxels, voxelizer_validation). A static library
    # (position-independent) so that svogi validate and the Python module's voxelize() and
    # validate() run the same code; it is not part of the installed package.
    add_library(svogi_voxelizer_validation STATIC validation/gpu_voxels.cpp
                                                  validation/voxelizer_validation.cpp)
    set_target_properties(svogi_voxelizer_validation PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_link_libraries(svogi_voxelizer_validation
        PUBLIC svogi_core svogi_gpu svogi_validation
        PRIVATE svogi_warnings)
    target_compile_definitions(svogi_voxelizer_validation PUBLIC SVOGI_HAVE_VALIDATION=1)
    # The commands (validate, export).
    target_sources(svogi PRIVATE validation/cmd_export.cpp validation/cmd_validate.cpp)
    target_link_libraries(svogi PRIVATE svogi_voxelizer_validation)
endif()
