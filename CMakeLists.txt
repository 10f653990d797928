# shaker: hybrid kinetic/continuum simulation of a vibrated granular gas.
cmake_minimum_required(VERSION 3.25)
project(shaker VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHAKER_WITH_MPI "Build MPI replica support" OFF)
option(SHAKER_WITH_PETSC "Build the PETSc SNES backend" ON)
option(SHAKER_WITH_SUNDIALS "Build the SUNDIALS KINSOL backend" ON)
option(SHAKER_BUILD_TESTS "Build the tests" ON)
option(SHAKER_BUILD_BENCH "Build the benchmarks" ON)

# Warnings for our own targets only (not for third-party headers).
add_library(shaker_warnings INTERFACE)
target_compile_options(shaker_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)

# --- dependencies, each the way its Debian package supports -------------------------------
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(GSL REQUIRED)
find_package(PkgConfig REQUIRED)
# toml++ ships a CMake config on Debian 12 (libtomlplusplus-dev 3.3).
find_package(tomlplusplus 3 REQUIRED CONFIG)
# Serial HDF5 explicitly: installing PETSc pulls in the OpenMPI HDF5, and pkg-config's "hdf5"
# then points there. The serial one lives under hdf5/serial.
set(HDF5_PREFER_PARALLEL OFF)
set(HDF5_USE_STATIC_LIBRARIES OFF)
find_package(HDF5 REQUIRED COMPONENTS C)
if(HDF5_IS_PARALLEL)
  message(FATAL_ERROR "shaker needs the serial HDF5 (libhdf5-dev); found a parallel one: ${HDF5_INCLUDE_DIRS}")
endif()
if(SHAKER_WITH_SUNDIALS)
  find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS kinsol nvecserial sunlinsolband sunmatrixband)
endif()
if(SHAKER_WITH_PETSC)
  pkg_check_modules(PETSc REQUIRED IMPORTED_TARGET PETSc)
endif()
if(SHAKER_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# Version string from git (falls back to the project version outside a checkout), refreshed at
# every build: cmake/version_header.cmake writes it into a generated header for core/version.cpp.
set(SHAKER_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/shaker_version_string.hpp)
add_custom_target(shaker_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DOUT=${SHAKER_VERSION_HEADER}
          -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/version_header.cmake
  BYPRODUCTS ${SHAKER_VERSION_HEADER}
  COMMENT "version string from git")

add_subdirectory(core)
add_subdirectory(md)
add_subdirectory(kinetic)
add_subdirectory(solvers)
add_subdirectory(coupling)
add_subdirectory(app)

if(SHAKER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(SHAKER_BUILD_BENCH)
  add_subdirectory(bench)
endif()
