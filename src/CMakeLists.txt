# The core: one folder per stage, every .cpp below src/ is part of the library.
file(GLOB_RECURSE SRMESH_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(srmesh_core SHARED ${SRMESH_CORE_SOURCES})
target_include_directories(srmesh_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE srmesh_opensubdiv)
target_compile_options(srmesh_core PRIVATE -Wall -Wextra)
target_link_options(srmesh_core PRIVATE -Wl,--no-undefined)
install(TARGETS srmesh_core LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
