# svogi_validation: exact CPU references for the voxelizer (CGAL) and an independent second
# opinion (OpenVDB). Only this target links CGAL and OpenVDB, so that svogi_core stays light
# (docs/architecture.md); the top level adds this folder only when both were found.
file(GLOB SVOGI_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(svogi_validation SHARED ${SVOGI_VALIDATION_SOURCES})
add_library(svogi::validation ALIAS svogi_validation)
set_target_properties(svogi_validation PROPERTIES EXPORT_NAME validation VERSION ${PROJECT_VERSION}
                                                  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(svogi_validation
    PUBLIC svogi_core
    PRIVATE svogi_warnings_only CGAL::CGAL OpenVDB::openvdb)
# Their headers must not trip -Werror: mark their include folders SYSTEM for this target.
foreach(svogi_dep CGAL::CGAL OpenVDB::openvdb)
    get_target_property(svogi_dep_dirs ${svogi_dep} INTERFACE_INCLUDE_DIRECTORIES)
    if(svogi_dep_dirs)
        target_include_directories(svogi_validation SYSTEM PRIVATE ${svogi_dep_dirs})
    endif()
endforeach()
# CGAL's filtered predicates and its AABB tree are template-heavy and slow at -O0; the
# references run over 75k-triangle meshes in the test suite, so optimise this target a little
# in Debug (assertions stay on): the validation tests take 29 s at -O0, 5 s at -O1.
target_compile_options(svogi_validation PRIVATE $<$<CONFIG:Debug>:-O1>)
# Nor are its files built with the sanitizers or full debug information (it links
# svogi_warnings_only, and -g1 keeps line tables for stack traces): compiling CGAL's and
# OpenVDB's templates with them was the longest part of CI. Measured on 2 cores for
# vdb_export.cpp: 166 s with ASan, UBSan and -g; 42 s with -g0 and no sanitizers. The code
# that calls into this library (tools/validation, the tests) keeps the sanitizers.
target_compile_options(svogi_validation PRIVATE $<$<CONFIG:Debug>:-g1>)
# GCC 12 at -O1 with the sanitizers reports boost::optional<Bounded_side> in CGAL's
# Point_inside_vertical_ray_cast (reached through Polygon_mesh_processing/orientation.h) as
# maybe-uninitialized after inlining it into this file; a known false positive of that warning
# for boost::optional, which SYSTEM include folders do not silence once inlined.
set_source_files_properties(cgal_reference.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
