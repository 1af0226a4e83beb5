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
# Installed binaries find srmesh's own libraries next to them or in ../lib (cmake --install
# --prefix P: P/bin/srmesh runs without the build tree); VTK and the rest are system libraries.
file(RELATIVE_PATH SRMESH_BIN_TO_LIB "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN")

option(SRMESH_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
if(SRMESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

include(cmake/SRMeshOpenSubdiv.cmake)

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
set(SRMESH_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/SRMesh")
vtk_module_build(
  MODULES ${srmesh_modules}
  PACKAGE SRMesh
  INSTALL_EXPORT SRMesh
  ARCHIVE_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/srmesh"
  CMAKE_DESTINATION "${SRMESH_CMAKE_DIR}"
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
# __init__.py knows the VTK it was built against and refuses another (issue 17).
configure_file(filters/python/__init__.py.in
  "${CMAKE_BINARY_DIR}/${SRMESH_PYTHON_DIR}/srmesh/__init__.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${SRMESH_PYTHON_DIR}/srmesh/__init__.py"
  DESTINATION "${SRMESH_PYTHON_DIR}/srmesh")

# find_package(SRMesh) from an install prefix gives SRMesh::Filters (and SRMesh::srmesh_core,
# which it links privately) with VTK, Eigen and Threads found.
include(CMakePackageConfigHelpers)
# Every VTK module the filters link, private ones too: the imported SRMesh::Filters names them
# (IMPORTED_LINK_DEPENDENT_LIBRARIES), so the package must find them all.
file(STRINGS filters/vtk.module _module_lines REGEX "^ *VTK::")
string(REGEX REPLACE " *VTK::" "" SRMESH_VTK_COMPONENTS "${_module_lines}")
string(REPLACE ";" " " SRMESH_VTK_COMPONENTS "${SRMESH_VTK_COMPONENTS}")
math(EXPR _vtk_next_minor "${VTK_MINOR_VERSION} + 1")
set(SRMESH_VTK_RANGE "${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}...<${VTK_MAJOR_VERSION}.${_vtk_next_minor}")
configure_package_config_file(cmake/SRMeshConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${SRMESH_CMAKE_DIR}/SRMeshConfig.cmake"
  INSTALL_DESTINATION "${SRMESH_CMAKE_DIR}")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${SRMESH_CMAKE_DIR}/SRMeshConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${SRMESH_CMAKE_DIR}/SRMeshConfig.cmake"
  "${CMAKE_BINARY_DIR}/${SRMESH_CMAKE_DIR}/SRMeshConfigVersion.cmake"
  DESTINATION "${SRMESH_CMAKE_DIR}")

add_subdirectory(apps)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

add_subdirectory(bench)
