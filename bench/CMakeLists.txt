# SPDX-License-Identifier: MIT
# Throughput benchmarks: build/bench/bench_throughput --help. The suite runs each once at a tiny
# size (label bench), so that none of them rots unnoticed.
add_executable(bench_throughput throughput.cpp)
target_link_libraries(bench_throughput PRIVATE hemosph_app)
# What the machine allows the pair loop (memory bandwidth, arithmetic rate per instruction set)
add_executable(bench_roofline roofline.cpp)
target_link_libraries(bench_roofline PRIVATE fmt::fmt OpenMP::OpenMP_CXX)
add_executable(bench_cells cells.cpp)
target_link_libraries(bench_cells PRIVATE hemosph_bodies fmt::fmt)
# Cost split fluid / coupling / Bullet of a coupled step with one cell: build/bench/bench_coupling
add_executable(bench_coupling coupling.cpp)
target_link_libraries(bench_coupling PRIVATE hemosph_coupling OpenMP::OpenMP_CXX)
target_include_directories(bench_coupling PRIVATE ${PROJECT_SOURCE_DIR})
# One case under variants of its keys, run alternately: build/bench/bench_case_variants --help
add_executable(bench_case_variants case_variants.cpp)
target_link_libraries(bench_case_variants PRIVATE hemosph_app)
# A step's cost per rank across ranks (docs/scaling.md): [mpirun -np N] build/bench/bench_rank_costs CASE.yaml
add_executable(bench_rank_costs rank_costs.cpp)
target_link_libraries(bench_rank_costs PRIVATE hemosph_app)
add_test(NAME bench_throughput_runs COMMAND bench_throughput 3000 --steps 1 --repeats 1 --threads 1 2)
add_test(NAME bench_throughput_dam_break_busy_runs
         COMMAND bench_throughput 3000 --scene dam_break --steps 1 --repeats 1 --threads 2 --busy 1)
add_test(NAME bench_cells_runs COMMAND bench_cells --repeats 1 --steps 2)
add_test(NAME bench_roofline_runs COMMAND bench_roofline --repeats 1 --threads 1)
add_test(NAME bench_coupling_runs COMMAND bench_coupling 2 1)
add_test(NAME bench_case_variants_runs
         COMMAND bench_case_variants ${PROJECT_SOURCE_DIR}/cases/validation/poiseuille_2d_isph.yaml --repeats 1
                 --variant "a: time.end=0.05s; output.interval=0.025s"
                 --variant "b: time.end=0.05s; output.interval=0.025s; methods.pressure_tolerance=1e-3")
add_test(NAME bench_rank_costs_runs
         COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe $<TARGET_FILE:bench_rank_costs>
                 ${PROJECT_SOURCE_DIR}/cases/validation/poiseuille_2d.yaml --steps 2 --warmup 1 --repeats 1)
set_tests_properties(bench_rank_costs_runs PROPERTIES ENVIRONMENT
                     "OMP_NUM_THREADS=1;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
set_tests_properties(bench_throughput_runs bench_throughput_dam_break_busy_runs bench_cells_runs bench_coupling_runs
                     bench_roofline_runs bench_case_variants_runs bench_rank_costs_runs
                     PROPERTIES LABELS bench TIMEOUT 300)
