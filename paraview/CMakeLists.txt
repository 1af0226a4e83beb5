# The ParaView plugin of srmesh: its own CMake project against Debian 12's ParaView 5.11, built by
# scripts/build-paraview-plugin.sh (which prepares the ParaView_DIR it needs). ParaView's VTK is
# 9.2: the filters of ../filters are compiled again here; the core (no VTK types) is either the
# library of an srmesh build (-DSRMESH_BUILD_DIR=..., fast) or compiled from ../src.
cmake_minimum_required(VERSION 3.16)
project(srmesh_paraview VERSION 0.1.0 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(BUILD_SHARED_LIBS ON CACHE BOOL "VTK modules must be shared" FORCE)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Without components ParaView's config asks for Qt5's CMake package.
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

set(SRMESH_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/..")
set(SRMESH_BUILD_DIR "" CACHE PATH "An srmesh build tree whose core library the plugin links")
if(SRMESH_BUILD_DIR)
  find_library(SRMESH_CORE_LIBRARY srmesh_core PATHS "${SRMESH_BUILD_DIR}/lib" NO_DEFAULT_PATH
    REQUIRED)
  add_library(srmesh_core SHARED IMPORTED GLOBAL)
  set_target_properties(srmesh_core PROPERTIES
    IMPORTED_LOCATION "${SRMESH_CORE_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${SRMESH_SOURCE_DIR}/src"
    INTERFACE_LINK_LIBRARIES "Eigen3::Eigen;Threads::Threads")
  message(STATUS "srmesh core: ${SRMESH_CORE_LIBRARY}")
else()
  include("${SRMESH_SOURCE_DIR}/cmake/SRMeshOpenSubdiv.cmake")
  add_subdirectory("${SRMESH_SOURCE_DIR}/src" srmesh_core)
endif()

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  PROVIDES_PLUGINS plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-5.11/plugins"
  PLUGINS ${plugins})

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
