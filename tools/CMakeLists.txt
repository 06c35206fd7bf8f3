# The svogi program: one executable, one function per subcommand (tools/cmd_*.cpp). The
# commands that need CGAL or OpenVDB (validate, export: tools/validation/) are built only when
# svogi_validation is; main() registers them under SVOGI_HAVE_VALIDATION.
file(GLOB SVOGI_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(svogi ${SVOGI_TOOL_SOURCES})
target_link_libraries(svogi PRIVATE svogi_core svogi_gpu CLI11::CLI11 svogi_warnings)
# svogi bench records the commit (git describe in the source folder) and finds the default
# scenes (data/meshes, ../shared/scenes/sponza) from here.
target_compile_definitions(svogi PRIVATE SVOGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET svogi_validation)
    file(GLOB SVOGI_VALIDATION_TOOL_SOURCES CONFIGURE_DEPENDS
         ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
    target_sources(svogi PRIVATE ${SVOGI_VALIDATION_TOOL_SOURCES})
    target_link_libraries(svogi PRIVATE svogi_validation)
    target_compile_definitions(svogi PRIVATE SVOGI_HAVE_VALIDATION=1)
endif()
