# The core: one folder per stage, every .cpp below src/ is part of the library.
file(GLOB_RECURSE SRMESH_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(srmesh_core SHARED ${SRMESH_CORE_SOURCES})
# The core's headers are not installed: installed, it is only the library SRMesh::Filters links.
target_include_directories(srmesh_core PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>")
target_link_libraries(srmesh_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE srmesh_opensubdiv)
target_compile_options(srmesh_core PRIVATE -Wall -Wextra)
target_link_options(srmesh_core PRIVATE -Wl,--no-undefined)
# In the export set SRMesh of the top-level project (SRMesh::srmesh_core); the ParaView plugin
# project adds this folder too and installs the library with its plugin.
install(TARGETS srmesh_core EXPORT SRMesh LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
