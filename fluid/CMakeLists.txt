# SPDX-License-Identifier: MIT
# The SPH fluid: particles, kernels, neighbour search, equations, time integration.
# Links Eigen, OpenMP and the header-only xsimd only: no Bullet, yaml-cpp or HDF5 (DESIGN.md section 2).
add_library(hemosph_fluid rates.cpp solver.cpp vector_pair_loop.cpp viscosity/implicit_morris_1997.cpp
                          pressure/ppe_cummins_rudman_1999.cpp)
target_include_directories(hemosph_fluid PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hemosph_fluid PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)
target_include_directories(hemosph_fluid SYSTEM PRIVATE ${XSIMD_INCLUDE_DIR})

# The vector pair loop, one object per instruction set from the same source, each with its flags (and only those
# objects: the library stays baseline x86-64 and picks the loop at run time, fluid/vector_pair_loop.hpp).
# -ffp-contract=off: no fused multiply-adds the scalar loop would not make. GCC 12 reports its own
# intrinsics' _mm512_undefined_pd() starting registers as maybe-uninitialised (as for -march=native).
foreach(isa avx2 avx512)
  add_library(hemosph_fluid_${isa} OBJECT vector_pair_loop_isa.cpp)
  target_link_libraries(hemosph_fluid_${isa} PRIVATE Eigen3::Eigen OpenMP::OpenMP_CXX)
  target_include_directories(hemosph_fluid_${isa} PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(hemosph_fluid_${isa} SYSTEM PRIVATE ${XSIMD_INCLUDE_DIR})
  set_target_properties(hemosph_fluid_${isa} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Eigen aligns its fixed-size types to the widest vector the flags allow (a 2x2 matrix to 32 bytes
  # with AVX, 16 in the baseline): held to the baseline's 16 so that every type has one layout and
  # one allocation in the whole program (a static_assert in fluid/field_registry.hpp checks it).
  target_compile_definitions(hemosph_fluid_${isa} PRIVATE EIGEN_MAX_ALIGN_BYTES=16)
  target_sources(hemosph_fluid PRIVATE $<TARGET_OBJECTS:hemosph_fluid_${isa}>)
endforeach()
target_compile_definitions(hemosph_fluid_avx2 PRIVATE HEMOSPH_VECTOR_ISA_AVX2)
target_compile_definitions(hemosph_fluid_avx512 PRIVATE HEMOSPH_VECTOR_ISA_AVX512)
# GCC 12 reports false (maybe-)uninitialized warnings inside Eigen's vector reductions; clang
# (the sanitizer build) has no -Wmaybe-uninitialized and rejects it under -Werror.
set(gcc_only_quiet $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
target_compile_options(hemosph_fluid_avx2 PRIVATE -mavx2 -mfma -ffp-contract=off ${gcc_only_quiet})
target_compile_options(hemosph_fluid_avx512 PRIVATE -mavx512f -mavx512dq -mavx512bw -mavx512vl -mavx512cd -mfma
                                                    -ffp-contract=off ${gcc_only_quiet} -Wno-uninitialized)

# The rank exchange over MPI (fluid/decomposition/mpi_slabs.hpp): its own library, so that the fluid
# core links no MPI and a run without mpirun never starts it.
add_library(hemosph_mpi decomposition/mpi_slabs.cpp)
target_link_libraries(hemosph_mpi PUBLIC hemosph_fluid MPI::MPI_CXX)
