# The plugin: the module SRMesh::Filters of ../../filters (compiled against ParaView's VTK) and
# its server-manager description. XML_DOCUMENTATION OFF: the documentation step needs Qt.
paraview_add_plugin(SRMesh
  VERSION "${PROJECT_VERSION}"
  MODULES SRMesh::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../../filters/vtk.module"
  SERVER_MANAGER_XML SRMesh.xml
  XML_DOCUMENTATION OFF)
