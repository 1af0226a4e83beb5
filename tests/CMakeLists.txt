find_package(GTest REQUIRED)
include(GoogleTest)

set(SRMESH_TESTING_DATA "${PROJECT_SOURCE_DIR}/testing_data")
set(SRMESH_PYTHONPATH "${CMAKE_BINARY_DIR}/${SRMESH_PYTHON_DIR}")

# Helpers shared by the C++ tests (procedural meshes, file paths, runs of the program).
add_library(srmesh_testlib STATIC test_meshes.cpp test_files.cpp)
target_include_directories(srmesh_testlib PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(srmesh_testlib PUBLIC srmesh_core GTest::gtest)
target_compile_definitions(srmesh_testlib PUBLIC
  SRMESH_TESTING_DATA="${SRMESH_TESTING_DATA}"
  SRMESH_BINARY="${CMAKE_BINARY_DIR}/bin/srmesh"
  SRMESH_BUILD_DIR="${CMAKE_BINARY_DIR}")

# Every tests/*_test.cpp is one GoogleTest executable.
file(GLOB SRMESH_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(src IN LISTS SRMESH_TEST_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE srmesh_testlib srmesh_cli srmesh_core SRMesh::Filters
    GTest::gtest GTest::gtest_main ${VTK_LIBRARIES})
  vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  # Tests that open X windows share the one virtual X server of xvfb-run and run one at a
  # time (under parallel ctest Xvfb was seen to refuse a connection now and then).
  set(_lock "")
  if(name MATCHES "^(render_test|remesh_test|cli_test)$")
    set(_lock RESOURCE_LOCK x11)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
    PROPERTIES ENVIRONMENT "SRMESH_TESTING_DATA=${SRMESH_TESTING_DATA}" ${_lock})
endforeach()

# Python tests: every tests/python/test_*.py runs with Debian's interpreter (the one with VTK).
find_program(SRMESH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(GLOB SRMESH_PY_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
foreach(py IN LISTS SRMESH_PY_TESTS)
  get_filename_component(name "${py}" NAME_WE)
  add_test(NAME python.${name} COMMAND ${SRMESH_SYSTEM_PYTHON} "${py}")
  set_tests_properties(python.${name} PROPERTIES RESOURCE_LOCK x11 ENVIRONMENT
    "PYTHONPATH=${SRMESH_PYTHONPATH};SRMESH_TESTING_DATA=${SRMESH_TESTING_DATA};SRMESH_BINARY=${CMAKE_BINARY_DIR}/bin/srmesh;SRMESH_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# Install into a temporary prefix, build a consumer of find_package(SRMesh) there, import the
# Python package and run the program from the prefix (issue 14).
add_test(NAME install.prefix_consumer_python
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh" "${CMAKE_BINARY_DIR}"
  "${PROJECT_SOURCE_DIR}")
set_tests_properties(install.prefix_consumer_python PROPERTIES TIMEOUT 600)

# Every crasher, hang or wrong answer kept from fuzzing (bench/fuzz.sh) and from the hostile
# tests of issue 17, replayed through `srmesh stats`: exit 3 and one error line each.
add_test(NAME fuzz_regressions COMMAND ${SRMESH_SYSTEM_PYTHON}
  "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions/replay.py" "$<TARGET_FILE:srmesh>"
  "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
