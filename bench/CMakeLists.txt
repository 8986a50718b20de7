# Benchmarks: run with ./scripts/bench (figures go to docs/BENCHMARKS.md; never asserted in tests).
add_executable(tfd_bench_edit bench_edit.cpp)
target_link_libraries(tfd_bench_edit PRIVATE tfdesigner_shell tfd_warnings)
add_executable(tfd_bench_boundary bench_boundary.cpp)
target_include_directories(tfd_bench_boundary PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tfd_bench_boundary PRIVATE tfd_genetic_widgets tfcore Qt6::Widgets tfd_warnings)
add_executable(tfd_bench_som bench_som.cpp)
target_link_libraries(tfd_bench_som PRIVATE tfcore tfd_warnings)
