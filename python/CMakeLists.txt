# The Python module `svogi` (docs/python.md): pybind11 from Debian (pybind11-dev), built against
# the system's Python 3, which the project's .venv runs too. Built to
# build/<preset>/python/svogi.cpython-*.so; `import svogi` with that folder on PYTHONPATH (the
# .venv has it, scripts/setup.sh), and installed under lib/python3/dist-packages.
set(PYBIND11_FINDPYTHON ON)
# The interpreter the tests and tools run (the .venv's, scripts/setup.sh), when there is one, so
# that the module is built for the Python that imports it.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/.venv/bin/python)
    set(Python_EXECUTABLE ${PROJECT_SOURCE_DIR}/.venv/bin/python)
endif()
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(svogi_python module.cpp scene.cpp renderer.cpp images.cpp)
set_target_properties(svogi_python PROPERTIES OUTPUT_NAME svogi
                                              LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                                              INSTALL_RPATH "$ORIGIN/../../../${CMAKE_INSTALL_LIBDIR}")  # from lib/python3/dist-packages
target_link_libraries(svogi_python PRIVATE svogi_core svogi_gpu svogi_warnings)
# voxelize() and validate() run svogi validate's code (tools/validation), built where CGAL and
# OpenVDB are.
if(TARGET svogi_voxelizer_validation)
    target_sources(svogi_python PRIVATE voxels.cpp)
    target_link_libraries(svogi_python PRIVATE svogi_voxelizer_validation)
endif()
target_compile_definitions(svogi_python PRIVATE SVOGI_VERSION="${PROJECT_VERSION}")
