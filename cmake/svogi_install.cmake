# The installed package (docs/library.md): `cmake --install build/PRESET --prefix P` puts
#   P/lib/libsvogi_{core,gpu,validation}.so and the image-codec module beside them,
#   P/include/svogi/{core,gpu,validation,shaders/shared}/... (the headers, included as
#     "core/..." or <svogi/core/...>),
#   P/share/svogi/shaders/ (what libsvogi_gpu reads at run time, found from its own folder),
#   P/lib/cmake/svogi/ (svogiConfig.cmake, its version file and the exported targets),
#   P/bin/svogi.
# Every path is relative to the prefix, so an installed tree can be moved as a whole.
include(CMakePackageConfigHelpers)

set(SVOGI_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/svogi)
set(SVOGI_INSTALL_SHADER_DIR ${CMAKE_INSTALL_DATADIR}/svogi/shaders)

set(svogi_installed_libraries svogi_core svogi_gpu)
if(TARGET svogi_validation)
    list(APPEND svogi_installed_libraries svogi_validation)
endif()
install(TARGETS ${svogi_installed_libraries} EXPORT svogiTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svogi ${CMAKE_INSTALL_INCLUDEDIR})
# libsvogi_core looks for the module beside itself first (core/io/image_codecs.cpp).
install(TARGETS svogi_image_codecs LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS svogi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The Python module, where Debian's python3 looks (PYTHONPATH=P/lib/python3/dist-packages for
# another prefix); its run path leads back to P/lib.
if(TARGET svogi_python)
    install(TARGETS svogi_python LIBRARY DESTINATION lib/python3/dist-packages)
endif()

set(svogi_header_folders core gpu)
if(TARGET svogi_validation)
    list(APPEND svogi_header_folders validation)
endif()
foreach(folder ${svogi_header_folders})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/
            DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svogi/${folder}
            FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
endforeach()
# The structs the C++ shares with GLSL, included by the C++ headers as "shaders/shared/...".
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/shared/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/svogi/shaders/shared)
# The shaders themselves, without the test suite's own kernels.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${SVOGI_INSTALL_SHADER_DIR}
        PATTERN "test" EXCLUDE)

install(EXPORT svogiTargets NAMESPACE svogi:: DESTINATION ${SVOGI_INSTALL_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/svogiConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/svogiConfig.cmake
                              INSTALL_DESTINATION ${SVOGI_INSTALL_CMAKE_DIR}
                              PATH_VARS SVOGI_INSTALL_SHADER_DIR)
# 0.x: a minor version may change the API, so only the same 0.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/svogiConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/svogiConfig.cmake ${PROJECT_BINARY_DIR}/svogiConfigVersion.cmake
        DESTINATION ${SVOGI_INSTALL_CMAKE_DIR})
