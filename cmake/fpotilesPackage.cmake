# SPDX-License-Identifier: MIT
# Installs fpo_runtime as the package `fpotiles`: headers, the library, the
# default store, a CMake package config (target fpo::runtime) and a pkg-config file. Included
# from lib/CMakeLists.txt, where the target is defined.
include(CMakePackageConfigHelpers)

set(FPO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fpotiles)

install(TARGETS fpo_runtime EXPORT fpotilesTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Only the public headers: nothing from src/ (or CGAL, OpenEXR) is installed.
install(FILES
    ${PROJECT_SOURCE_DIR}/lib/include/fpo/fpo.h
    ${PROJECT_SOURCE_DIR}/lib/include/fpo/fpo.hpp
    ${PROJECT_SOURCE_DIR}/lib/include/fpo/sample.h
    ${PROJECT_SOURCE_DIR}/lib/include/fpo/sample_format.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fpo)

# The default store (fpo_store_open_default), read-only data beside the library.
if(EXISTS ${FPO_DEFAULT_STORE_SOURCE})
  install(FILES ${FPO_DEFAULT_STORE_SOURCE} DESTINATION ${CMAKE_INSTALL_DATADIR}/fpotiles)
else()
  message(WARNING "${FPO_DEFAULT_STORE_SOURCE} is missing: the package installs no default store")
endif()

install(EXPORT fpotilesTargets NAMESPACE fpo:: DESTINATION ${FPO_CMAKE_DIR})
# The same targets for find_package() straight from this build tree.
export(EXPORT fpotilesTargets NAMESPACE fpo::
  FILE ${PROJECT_BINARY_DIR}/fpotilesTargets.cmake)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fpotilesConfig.cmake.in
  ${PROJECT_BINARY_DIR}/fpotilesConfig.cmake
  INSTALL_DESTINATION ${FPO_CMAKE_DIR})
# 0.x: a minor release may change the API, so only the same minor matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fpotilesConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fpotilesConfig.cmake
              ${PROJECT_BINARY_DIR}/fpotilesConfigVersion.cmake
  DESTINATION ${FPO_CMAKE_DIR})

# pkg-config. The prefix is found relative to the .pc file, so the package
# works wherever `cmake --install --prefix` puts it. A static library must
# name its dependencies in Libs/Requires, since most callers do not pass
# --static: SQLite, threads and the C++ runtime (the library is C++ inside).
set(FPO_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH FPO_PC_TO_PREFIX /prefix/${FPO_PC_DIR} /prefix)
string(REGEX REPLACE "/$" "" FPO_PC_TO_PREFIX "${FPO_PC_TO_PREFIX}")
if(fpo_runtime_type STREQUAL "STATIC_LIBRARY")
  set(FPO_PC_REQUIRES "Requires: sqlite3")
  set(FPO_PC_LIBS_EXTRA "${CMAKE_THREAD_LIBS_INIT}")
  foreach(lib IN LISTS CMAKE_CXX_IMPLICIT_LINK_LIBRARIES)
    if(NOT lib MATCHES "^(c|gcc|gcc_s|gcc_eh)$")
      string(APPEND FPO_PC_LIBS_EXTRA " -l${lib}")
    endif()
  endforeach()
else()
  set(FPO_PC_REQUIRES "Requires.private: sqlite3")
  set(FPO_PC_LIBS_EXTRA "")
endif()
string(STRIP "${FPO_PC_LIBS_EXTRA}" FPO_PC_LIBS_EXTRA)
configure_file(${PROJECT_SOURCE_DIR}/cmake/fpotiles.pc.in ${PROJECT_BINARY_DIR}/fpotiles.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fpotiles.pc DESTINATION ${FPO_PC_DIR})
