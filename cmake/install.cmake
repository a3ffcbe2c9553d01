# `cmake --install`: the drop-in static library.
#
#   <prefix>/lib/libfastcorner.a                 core + every compiled kernel's objects
#   <prefix>/include/fastcorner/fastcorner.h, .hpp
#   <prefix>/lib/cmake/fastcorner/              find_package(fastcorner) -> fastcorner::fastcorner
#   <prefix>/lib/pkgconfig/fastcorner.pc
#   <prefix>/share/doc/fastcorner/LICENSE
#
# The kernel object libraries are already inside libfastcorner.a ($<TARGET_OBJECTS> sources,
# docs/STYLE.md pitfall 7), so the export set holds the one target and nothing else. Both
# package files locate the prefix relative to themselves: `cmake --install --prefix DIR`
# and moving the tree afterwards both work.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FASTCORNER_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fastcorner)

install(TARGETS fastcorner EXPORT fastcornerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/fastcorner/fastcorner.h include/fastcorner/fastcorner.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fastcorner)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(EXPORT fastcornerTargets NAMESPACE fastcorner:: DESTINATION ${FASTCORNER_CMAKE_DIR})

configure_package_config_file(cmake/fastcornerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fastcornerConfig.cmake
  INSTALL_DESTINATION ${FASTCORNER_CMAKE_DIR})
# 0.x: a minor release may change the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fastcornerConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fastcornerConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/fastcornerConfigVersion.cmake
  DESTINATION ${FASTCORNER_CMAKE_DIR})

# pkg-config: prefix relative to the .pc file's own directory (${pcfiledir}).
file(RELATIVE_PATH FASTCORNER_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" FASTCORNER_PC_TO_PREFIX "${FASTCORNER_PC_TO_PREFIX}")
configure_file(cmake/fastcorner.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fastcorner.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fastcorner.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
