# SPDX-License-Identifier: MIT
# Throughput benchmarks (not part of the test suite): build/bench/bench_throughput --help
add_executable(bench_throughput throughput.cpp)
target_link_libraries(bench_throughput PRIVATE hemosph_app)
add_executable(bench_cells cells.cpp)
target_link_libraries(bench_cells PRIVATE hemosph_bodies fmt::fmt)
