# SPDX-License-Identifier: MIT
# The SPH fluid: particles, kernels, neighbour search, equations, time integration.
# Links Eigen and OpenMP only: no Bullet, yaml-cpp or HDF5 (DESIGN.md section 2).
add_library(hemosph_fluid rates.cpp solver.cpp viscosity/implicit_morris_1997.cpp pressure/ppe_cummins_rudman_1999.cpp)
target_include_directories(hemosph_fluid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hemosph_fluid PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
