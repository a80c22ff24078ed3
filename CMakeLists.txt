cmake_minimum_required(VERSION 3.18)
project(compax LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5-openmpi)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
find_package(MPI REQUIRED COMPONENTS C)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)

# gmsh ships no CMake config on Debian: locate header and library directly.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)

# One static library per component, so each can be built and tested on its own.
set(COMPAX_COMMON_LIBS PkgConfig::PETSC MPI::MPI_C Eigen3::Eigen)
function(compax_component name)
  cmake_parse_arguments(C "" "" "SOURCES;DEPS" ${ARGN})
  add_library(compax_${name} STATIC ${C_SOURCES})
  target_include_directories(compax_${name} PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(compax_${name} PUBLIC ${COMPAX_COMMON_LIBS} ${C_DEPS})
  target_compile_definitions(compax_${name} PUBLIC COMPAX_SOURCE_DIR="${CMAKE_SOURCE_DIR}" EIGEN_NO_DEBUG)
  target_compile_options(compax_${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

file(GLOB MATERIALS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/materials/*.cc)
file(GLOB MESHING_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/meshing/*.cc)
file(GLOB CONTACT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/contact/*.cc)
file(GLOB UTILS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/utils/*.cc)
file(GLOB IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/output/*Writer.cc)
file(GLOB_RECURSE SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solver/*.cc)
list(REMOVE_ITEM SOLVER_SOURCES ${CMAKE_SOURCE_DIR}/solver/main.cc ${IO_SOURCES})

compax_component(utils SOURCES ${UTILS_SOURCES})
compax_component(materials SOURCES ${MATERIALS_SOURCES} DEPS compax_utils)
compax_component(meshing SOURCES ${MESHING_SOURCES} DEPS ${GMSH_LIBRARY} compax_utils)
target_include_directories(compax_meshing PUBLIC ${GMSH_INCLUDE_DIR})
compax_component(io SOURCES ${IO_SOURCES} DEPS compax_utils PkgConfig::HDF5)
compax_component(contact SOURCES ${CONTACT_SOURCES} DEPS compax_utils)
compax_component(solver SOURCES ${SOLVER_SOURCES}
  DEPS compax_materials compax_meshing compax_io compax_contact compax_utils PkgConfig::YAML)

add_executable(compax solver/main.cc)
target_link_libraries(compax PRIVATE compax_solver)
set_target_properties(compax PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
