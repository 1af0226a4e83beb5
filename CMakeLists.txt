cmake_minimum_required(VERSION 3.16)
project(srmesh VERSION 0.1.0 LANGUAGES C CXX)

# Debian's VTK defaults to absolute install paths; GNUInstallDirs must come first.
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

option(SRMESH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(SRMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# Debian's OpenSubdiv CMake package names static libraries that are not shipped: find it by hand.
find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
add_library(srmesh_opensubdiv INTERFACE IMPORTED)
set_target_properties(srmesh_opensubdiv PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${OSD_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${OSD_CPU_LIBRARY}")

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc
  FiltersCore FiltersGeneral FiltersModeling FiltersSources FiltersExtraction
  IOCore IOPLY IOGeometry IOXML IOLegacy IOImage
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  InteractionStyle ChartsCore ViewsContext2D RenderingContext2D RenderingContextOpenGL2
  TestingRendering
  Python WrappingPythonCore)

# Algorithmic core: plain C++17 + Eigen (+ OpenSubdiv), no VTK types.
add_subdirectory(src)

# VTK filter module, wrapped for Python as package "srmesh".
vtk_module_scan(
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/filters/vtk.module"
  REQUEST_MODULES SRMesh::Filters
  PROVIDES_MODULES srmesh_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${srmesh_modules}
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/srmesh"
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/srmesh"
  VERSION ${PROJECT_VERSION})

set(SRMESH_PYTHON_DIR "lib/python3/dist-packages")
vtk_module_wrap_python(
  MODULES ${srmesh_modules}
  TARGET SRMesh::Python
  PYTHON_PACKAGE srmesh
  MODULE_DESTINATION "${SRMESH_PYTHON_DIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  BUILD_STATIC OFF
  INSTALL_HEADERS OFF)
configure_file(filters/python/__init__.py
  "${CMAKE_BINARY_DIR}/${SRMESH_PYTHON_DIR}/srmesh/__init__.py" COPYONLY)

add_subdirectory(apps)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

add_subdirectory(bench)
