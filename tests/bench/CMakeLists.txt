# Benchmarks: programs that print figures; built by CI and run there, never
# timed tests.
add_executable(bench_open_water bench_open_water.c)
target_link_libraries(bench_open_water PRIVATE ihi::ihi m)
add_executable(bench_ice bench_ice.c)
target_link_libraries(bench_ice PRIVATE ihi::ihi m)
add_executable(soak_ice soak_ice.c)
target_link_libraries(soak_ice PRIVATE ihi::ihi m)
add_executable(bench_edges bench_edges.c)
target_link_libraries(bench_edges PRIVATE ihi::ihi m)
add_executable(bench_cases bench_cases.c)
target_link_libraries(bench_cases PRIVATE ihi::ihi m)
