# Every public vtkSR*.h in this folder is a wrapped class of the module; headers named
# *Internal.h are private (they may mention core types and are not wrapped).
file(GLOB _public_headers RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkSR*.h")
list(FILTER _public_headers EXCLUDE REGEX "Internal\\.h$")
set(classes)
foreach(_h IN LISTS _public_headers)
  get_filename_component(_c "${_h}" NAME_WE)
  list(APPEND classes "${_c}")
endforeach()
file(GLOB _private_headers RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*Internal.h")
file(GLOB _private_sources RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*Internal.cxx")
vtk_module_add_module(SRMesh::Filters
  CLASSES ${classes}
  SOURCES ${_private_sources}
  PRIVATE_HEADERS ${_private_headers})
vtk_module_link(SRMesh::Filters PRIVATE srmesh_core)
