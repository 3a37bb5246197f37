# Install rules: `cmake --install BUILD --prefix P` puts the engine where another project finds it.
#   P/include/coverbal/*.h                         the public headers (the whole folder)
#   P/lib/libcoverbal.a (or .so)                   the engine
#   P/lib/cmake/coverbal/                          find_package(coverbal CONFIG) -> coverbal::coverbal
#   P/lib/pkgconfig/coverbal.pc                    pkg-config --static --cflags --libs coverbal
#   P/bin/coverbal                                 the command
#   P/share/coverbal/data/                         the model's data files (skeleton, limits, vocabulary, ...)
#   P/share/doc/coverbal/                          README.md, LICENSE
include(CMakePackageConfigHelpers)

set(COVERBAL_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/coverbal)
set(COVERBAL_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/coverbal/data)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/coverbal DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS coverbal EXPORT coverbal-targets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT coverbal-targets NAMESPACE coverbal:: DESTINATION ${COVERBAL_INSTALL_CMAKEDIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/coverbal-config.cmake.in
  ${PROJECT_BINARY_DIR}/coverbal-config.cmake
  INSTALL_DESTINATION ${COVERBAL_INSTALL_CMAKEDIR}
  PATH_VARS COVERBAL_INSTALL_DATADIR)
# 0.x: a minor version may change the API, so only the same major.minor satisfies a request.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/coverbal-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/coverbal-config.cmake ${PROJECT_BINARY_DIR}/coverbal-config-version.cmake
  DESTINATION ${COVERBAL_INSTALL_CMAKEDIR})

# The .pc file finds its prefix from its own place (${pcfiledir}), so an installed tree can be moved.
file(RELATIVE_PATH COVERBAL_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" COVERBAL_PC_TO_PREFIX "${COVERBAL_PC_TO_PREFIX}")
configure_file(${CMAKE_CURRENT_LIST_DIR}/coverbal.pc.in ${PROJECT_BINARY_DIR}/coverbal.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/coverbal.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

install(TARGETS coverbal_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${COVERBAL_INSTALL_DATADIR})
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
