# SPDX-License-Identifier: MIT
# The hemosph command: YAML cases -> scene, run loop, outputs, check and validate.
# yaml-cpp, HDF5 and muparser are used here and nowhere else.
add_library(hemosph_app
  case/units.cpp case/schema.cpp case/reader.cpp case/reader_expressions.cpp case/case_record.cpp case/text_file.cpp case/expression.cpp output/provenance.cpp
  errors.cpp experiment.cpp geometry.cpp scene.cpp run_loop.cpp check.cpp validate.cpp
  scene/run_settings.cpp scene/resolution.cpp scene/fluid_section.cpp scene/forcing.cpp scene/time_compression_section.cpp scene/flow_scales.cpp
  scene/sound_speed.cpp scene/methods_section.cpp scene/rules.cpp scene/bodies_section.cpp scene/fluid_placement.cpp
  scene/solute_start.cpp scene/open_boundaries_section.cpp scene/initial_conditions.cpp observers/blow_up_checks.cpp observers/registry.cpp
  output/snapshot_writer.cpp output/probe_writer.cpp output/vessel_probe.cpp output/checkpoint.cpp output/cell_surface_writer.cpp output/summary_file.cpp output/output_folder.cpp output/hdf5_errors.cpp
  cells/cell_inflow.cpp cells/cell_model.cpp cells/cells_in_flow.cpp cells/stretch_experiment.cpp porous/drug_walk.cpp porous/drug_walk_check.cpp
  validation/morris_1997.cpp validation/womersley.cpp validation/monitor.cpp validation/validation_types.cpp validation/time_compression.cpp
  validation/morris_1997_monitor.cpp validation/hydrostatic_monitor.cpp validation/womersley_monitor.cpp validation/stenosis_monitor.cpp
  validation/cylinder_array_monitor.cpp validation/diffusion_erfc_monitor.cpp
  validation/brinkman_channel_monitor.cpp validation/open_channel_monitor.cpp validation/darcy_injection_monitor.cpp validation/open_stenosis_monitor.cpp validation/open_womersley_monitor.cpp validation/jeffery_monitor.cpp
  validation/rbc_capillary_monitor.cpp validation/rbc_shear_monitor.cpp
  validation/fahraeus_lindqvist_monitor.cpp ranks/rank_group.cpp ranks/split_scene.cpp)
target_include_directories(hemosph_app PUBLIC ${PROJECT_SOURCE_DIR})
# The version and commit (app/build_info.hpp): written at configure time and refreshed at every build.
set(build_info_args -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
    -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${build_info_args})
add_custom_target(hemosph_build_info COMMAND ${CMAKE_COMMAND} ${build_info_args}
                  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp VERBATIM)
target_sources(hemosph_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_dependencies(hemosph_app hemosph_build_info)
target_link_libraries(hemosph_app PUBLIC hemosph_coupling hemosph_mpi yaml-cpp spdlog::spdlog nlohmann_json::nlohmann_json
                      PRIVATE HDF5::HDF5 PkgConfig::MUPARSER)

add_executable(hemosph main.cpp)
target_compile_definitions(hemosph PRIVATE HEMOSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(hemosph PRIVATE hemosph_app CLI11::CLI11)
set_target_properties(hemosph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
