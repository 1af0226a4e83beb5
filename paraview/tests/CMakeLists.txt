# Plugin tests: pvpython / pvbatch of the private ParaView root (scripts/build-paraview-plugin.sh).
# pvpython exits 0 after a vtkErrorMacro, so every test fails on an error line in its output
# (FAIL_REGULAR_EXPRESSION; a pass expression would hide a non-zero exit).
set(SRMESH_PV_ROOT "" CACHE PATH "The private ParaView root with python3-paraview unpacked")
if(NOT SRMESH_PV_ROOT)
  message(STATUS "SRMESH_PV_ROOT not set: no plugin tests")
  return()
endif()
set(_pvpython "${SRMESH_PV_ROOT}/usr/bin/pvpython3.11")
set(_pvbatch "${SRMESH_PV_ROOT}/usr/bin/pvbatch3.11")
set(_plugin "$<TARGET_FILE:SRMesh>")
set(_env
  "PYTHONPATH=${SRMESH_PV_ROOT}/usr/lib/python3/dist-packages"
  "SRMESH_PLUGIN=${_plugin}"
  "SRMESH_TESTING_DATA=${SRMESH_SOURCE_DIR}/testing_data"
  "SRMESH_BINARY=$<$<BOOL:${SRMESH_BUILD_DIR}>:${SRMESH_BUILD_DIR}/bin/srmesh>"
  "SRMESH_PVPYTHON=${_pvpython}")
set(_fail "ERR\\|;ERROR;Traceback;Segmentation fault;Aborted")

add_test(NAME paraview.pvpython_plugin
  COMMAND "${_pvpython}" "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin.py")
add_test(NAME paraview.pvbatch_screenshot
  COMMAND "${_pvbatch}" "${CMAKE_CURRENT_SOURCE_DIR}/test_screenshot.py"
  "${CMAKE_BINARY_DIR}/screenshots/kitten_quality.png")
set_tests_properties(paraview.pvpython_plugin paraview.pvbatch_screenshot PROPERTIES
  ENVIRONMENT "${_env}" FAIL_REGULAR_EXPRESSION "${_fail}" TIMEOUT 300 RESOURCE_LOCK x11)

# The GUI: auto-loaded through PV_PLUGIN_PATH, the screenshot of the README.
add_test(NAME paraview.gui_autoload
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/test_gui.sh"
  "${CMAKE_BINARY_DIR}/screenshots/paraview_gui.png")
set_tests_properties(paraview.gui_autoload PROPERTIES
  ENVIRONMENT "${_env};PV_PLUGIN_PATH=$<TARGET_FILE_DIR:SRMesh>"
  FAIL_REGULAR_EXPRESSION "${_fail}" TIMEOUT 300 RESOURCE_LOCK x11)
