# SPDX-License-Identifier: MIT
# GoogleTest suites through ctest. Labels: fluid, app, validation, cells, stability, coupling, porous, mpi (default suite);
# full (long validations, excluded by scripts/test.sh).
include(GoogleTest)

function(hemosph_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hemosph_app GTest::gtest_main HDF5::HDF5)
  target_compile_definitions(${name} PRIVATE HEMOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # ctest runs two tests at once on two cores: one OpenMP thread each, or the spinning threads of
  # two processes fight over the cores (a 8 s test took 120 s). Tests that need threads set them.
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} ENVIRONMENT OMP_NUM_THREADS=1 DISCOVERY_TIMEOUT 60)
endfunction()

hemosph_test(test_fluid fluid
  fluid/test_kernels.cpp fluid/test_neighbours.cpp fluid/test_eos.cpp fluid/test_conservation.cpp fluid/test_buffer_zones.cpp
  fluid/test_forcing_shifting.cpp fluid/test_field_registry.cpp fluid/test_verlet_list.cpp
  fluid/test_fields_by_need.cpp fluid/test_slab_decomposition.cpp fluid/test_pairs_once.cpp
  fluid/test_vector_pair_loop.cpp)
# The vector pair loop's objects share no inline code with the baseline build (the script says why).
add_test(NAME isa_objects_share_no_code COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fluid/isa_objects_share_no_code.sh
         $<TARGET_OBJECTS:hemosph_fluid_avx2> $<TARGET_OBJECTS:hemosph_fluid_avx512>)
set_tests_properties(isa_objects_share_no_code PROPERTIES LABELS fluid)

hemosph_test(test_app app
  app/test_units.cpp app/test_case_errors.cpp app/test_output.cpp app/test_restart.cpp app/test_blow_up.cpp
  app/test_drug_crossing.cpp app/test_inertia_scale.cpp app/test_initial_conditions.cpp app/test_check_ranks.cpp
  app/test_check_advice.cpp)

add_test(NAME broken_cases_cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/broken_cases_cli.sh $<TARGET_FILE:hemosph>
         ${CMAKE_CURRENT_SOURCE_DIR}/cases_broken)
set_tests_properties(broken_cases_cli PROPERTIES LABELS app ENVIRONMENT OMP_NUM_THREADS=1)
# The command-line tests: SCRIPT HEMOSPH SOURCE_DIR, one thread, label app.
function(hemosph_cli_test name script timeout)
  add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:hemosph> ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS app ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT ${timeout} ${ARGN})
endfunction()
hemosph_cli_test(exit_status_cli app/exit_status_cli.sh 120)
hemosph_cli_test(file_references_cli app/file_references_cli.sh 300)
hemosph_cli_test(disk_full_cli app/disk_full_cli.sh 300)
hemosph_cli_test(python_reader python/python_reader.sh 300)
hemosph_cli_test(stop_and_restart_cli app/stop_and_restart_cli.sh 300)
hemosph_cli_test(cell_inflow_cli app/cell_inflow_cli.sh 1800)
set_tests_properties(cell_inflow_cli PROPERTIES LABELS full ENVIRONMENT OMP_NUM_THREADS=2)
hemosph_cli_test(output_folder_cli app/output_folder_cli.sh 300)
add_test(NAME kill_loop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/kill_loop.sh $<TARGET_FILE:hemosph> ${PROJECT_SOURCE_DIR} 30)
set_tests_properties(kill_loop PROPERTIES LABELS full ENVIRONMENT OMP_NUM_THREADS=1 TIMEOUT 1800)
# The sanitizer build and a short libFuzzer run (builds build-fuzz/ with clang): ctest -L sanitize.
add_test(NAME sanitize_and_fuzz COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 30)
set_tests_properties(sanitize_and_fuzz PROPERTIES LABELS "full;sanitize" TIMEOUT 3600)

# Stability where methods fail: a quick subset in the default suite (label stability).
hemosph_test(test_stability stability stability/test_stability.cpp)

# Red blood cells (bodies/cells): membrane forces, the Bullet cell, stretching.
hemosph_test(test_cells cells bodies/test_membrane_terms.cpp bodies/test_red_blood_cell.cpp bodies/test_rbc_stretch_case.cpp
  bodies/test_cell_population.cpp bodies/test_growth_packing.cpp)

hemosph_test(test_hostile_input app fuzz/test_hostile_input.cpp)

# The libFuzzer binary of the same targets (scripts/fuzz.sh configures a clang build with it).
if(HEMOSPH_FUZZ)
  add_executable(fuzz_case_loader fuzz/libfuzzer_case_loader.cpp)
  target_link_libraries(fuzz_case_loader PRIVATE hemosph_app)
  target_compile_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_case_loader PRIVATE -fsanitize=fuzzer)
endif()

hemosph_test(test_validation validation
  validation/test_morris_1997.cpp validation/test_hydrostatic.cpp validation/test_womersley.cpp
  validation/test_stenosis.cpp validation/test_vessels.cpp validation/test_implicit_viscosity.cpp validation/test_isph.cpp
  validation/test_time_compression.cpp validation/test_cylinder_array.cpp validation/test_pries_fits.cpp
  validation/test_solute_diffusion.cpp validation/test_cell_rotation.cpp validation/test_open_boundaries.cpp)

# The full-resolution validation table: ctest -L full, or build/hemosph validate --full. Hours on
# 2 cores (rbc_shear at 0.5 um alone is 7.2 h by `hemosph check`, rbc_capillary 78 min).
add_test(NAME validate_full COMMAND hemosph validate --full --overwrite --out ${CMAKE_BINARY_DIR}/validate_full
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(validate_full PROPERTIES LABELS full TIMEOUT 43200)

# Installs ParaView (0.5 GB) the first time; skipped (77) only where it cannot.
hemosph_cli_test(paraview_opens_xdmf app/paraview_open.sh 900 SKIP_RETURN_CODE 77)

# The coupling layer (coupling/): action = reaction, conservation, no penetration, rest, Galilean
# invariance, determinism, the added-mass limit.
hemosph_test(test_coupling coupling coupling/test_coupling.cpp coupling/test_coupling_cases.cpp)
hemosph_test(test_cell_coupling coupling coupling/test_cell_coupling.cpp coupling/test_cytoplasm.cpp
             coupling/test_immersed_boundary.cpp coupling/test_membrane_barrier.cpp coupling/test_cell_inflow.cpp)

# Drug particles in porous media (fluid/brownian_drug.hpp, bodies/porous/): the walk, the matrix,
# the cases.
hemosph_test(test_porous porous porous/test_brownian_drug.cpp porous/test_drug_walk_cases.cpp
  porous/test_drug_in_matrix_flow.cpp porous/test_advection_diffusion_1d.cpp)

# The fluid across ranks (issue 22): one binary under mpiexec at 2 and 3 ranks, oversubscribed on
# two cores (label mpi; in the default suite). Open MPI refuses root without the two variables.
add_executable(test_mpi mpi/mpi_main.cpp mpi/test_rank_exchange.cpp mpi/test_collective_output.cpp)
target_link_libraries(test_mpi PRIVATE hemosph_app hemosph_mpi GTest::gtest HDF5::HDF5)
target_compile_definitions(test_mpi PRIVATE HEMOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(ranks 2 3)
  add_test(NAME mpi_rank_exchange_${ranks} COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${ranks}
           --oversubscribe $<TARGET_FILE:test_mpi>)
  set_tests_properties(mpi_rank_exchange_${ranks} PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS ${ranks}
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endforeach()
add_test(NAME mpi_hemosph_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/hemosph_across_ranks.sh $<TARGET_FILE:hemosph>
         ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
set_tests_properties(mpi_hemosph_run PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2)
add_test(NAME mpi_rank_dies COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_dies.sh $<TARGET_FILE:hemosph>
         ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
set_tests_properties(mpi_rank_dies PROPERTIES LABELS mpi TIMEOUT 600 PROCESSORS 2)
