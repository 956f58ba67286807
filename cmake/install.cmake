# Installation and the exported CMake package: `cmake --install build --prefix PREFIX` puts
#   PREFIX/lib/libpantopt_<layer>.a          the six layer libraries (static)
#   PREFIX/include/pantopt/<layer>/*.hpp     their public headers (not the internal ones below)
#                                            and the generated pantopt/core/version.hpp
#   PREFIX/bin/pantopt                       the executable
#   PREFIX/share/pantopt/                    data/ (found by the installed executable at run time)
#   PREFIX/lib/cmake/pantopt/                pantoptConfig.cmake, pantoptConfigVersion.cmake and
#                                            the exported targets pantopt::<layer>, pantopt::pantopt
# so that a consumer does find_package(pantopt) and target_link_libraries(app pantopt::doe).
include(CMakePackageConfigHelpers)

set(PANTOPT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/pantopt)

get_property(pantopt_layer_targets GLOBAL PROPERTY PANTOPT_LAYER_TARGETS)
install(TARGETS ${pantopt_layer_targets} pantopt
        EXPORT pantoptTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Public headers: every pantopt/<layer>/**.hpp except the internal ones (cmake/internal_headers.txt),
# which only their own layer includes.
file(STRINGS ${PROJECT_SOURCE_DIR}/cmake/internal_headers.txt pantopt_internal_headers
     REGEX "^pantopt/")
set(pantopt_internal_excludes)
foreach(entry ${pantopt_internal_headers})
  string(REGEX REPLACE "/$" "" entry "${entry}")
  string(REPLACE "." "\\." entry "${entry}")
  list(APPEND pantopt_internal_excludes REGEX "/${entry}$" EXCLUDE)
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/pantopt/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pantopt
        FILES_MATCHING PATTERN "*.hpp" ${pantopt_internal_excludes})
install(FILES ${PANTOPT_GENERATED_INCLUDE_DIR}/pantopt/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pantopt/core)

# The data folder, without stores or run folders a local `pantopt run data/...` may have left.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/
        DESTINATION ${PANTOPT_INSTALL_DATADIR}
        PATTERN "*.db" EXCLUDE
        PATTERN "*.db-wal" EXCLUDE
        PATTERN "*.db-shm" EXCLUDE
        PATTERN "*.work" EXCLUDE)

install(EXPORT pantoptTargets
        NAMESPACE pantopt::
        FILE pantoptTargets.cmake
        DESTINATION ${PANTOPT_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pantoptConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/pantoptConfig.cmake
                              INSTALL_DESTINATION ${PANTOPT_INSTALL_CMAKEDIR}
                              PATH_VARS PANTOPT_INSTALL_DATADIR)
# 0.x: a new minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/pantoptConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/pantoptConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/pantoptConfigVersion.cmake
        DESTINATION ${PANTOPT_INSTALL_CMAKEDIR})
