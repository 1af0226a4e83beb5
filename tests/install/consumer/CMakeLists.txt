# A project outside srmesh that uses the installed package (tests/install/test_install.sh).
cmake_minimum_required(VERSION 3.16)
project(srmesh_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(SRMesh 0.1 REQUIRED)
find_package(VTK REQUIRED COMPONENTS FiltersSources)
add_executable(consumer consumer.cxx)
target_link_libraries(consumer PRIVATE SRMesh::Filters VTK::FiltersSources)
