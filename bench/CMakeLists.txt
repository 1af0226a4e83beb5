# Benchmarks: built with the project, never part of ctest.
file(GLOB SRMESH_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cxx")
foreach(src IN LISTS SRMESH_BENCH_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE srmesh_cli srmesh_core SRMesh::Filters ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
endforeach()
