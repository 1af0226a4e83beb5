# Debian's OpenSubdiv CMake package names static libraries that are not shipped: find it by hand.
# Defines the target srmesh_opensubdiv (used by src/; included by the top-level project and the
# ParaView plugin project).
if(NOT TARGET srmesh_opensubdiv)
  find_path(OSD_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
  find_library(OSD_CPU_LIBRARY NAMES osdCPU REQUIRED)
  add_library(srmesh_opensubdiv INTERFACE IMPORTED)
  set_target_properties(srmesh_opensubdiv PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OSD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${OSD_CPU_LIBRARY}")
endif()
