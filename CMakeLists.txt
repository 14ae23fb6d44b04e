# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
# C is enabled because FindHDF5's try_compile needs it (see ../shared/notes/stack.md).
project(hemosph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEMOSPH_NATIVE "Tune for this CPU (-march=native); the binary may not run elsewhere" OFF)
option(HEMOSPH_WERROR "Treat warnings as errors" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(HEMOSPH_WERROR)
  add_compile_options(-Werror)
endif()
if(HEMOSPH_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 reports a false -Wmaybe-uninitialized inside Eigen's AVX-512 reductions (predux).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
# xsimd (header-only; its CMake package names an xtl library Debian does not ship): the header only.
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)  # expressions in case files
# The parallel HDF5 (Open MPI's build): snapshots across ranks are written collectively into one
# file (issue 22); a run on one process uses it as the serial one. scripts/setup.sh installs it.
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "hemosph needs the parallel HDF5 (Debian 12: libhdf5-openmpi-dev; scripts/setup.sh installs it), "
                      "found the serial one (${HDF5_C_INCLUDE_DIRS}); after installing it configure a fresh build folder "
                      "or run: cmake -U 'HDF5*' build")
endif()
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
# Several ranks (issue 22): OpenMPI from Debian (scripts/setup.sh installs it).
find_package(MPI REQUIRED COMPONENTS CXX)

# Module direction (DESIGN.md section 2): app -> coupling -> {fluid, bodies}.
# fluid links Eigen and OpenMP only; bodies adds Bullet; yaml-cpp and HDF5 only in app.
add_subdirectory(fluid)
add_subdirectory(bodies)
add_subdirectory(coupling)
add_subdirectory(app)

enable_testing()
add_subdirectory(tests)
add_subdirectory(bench)
