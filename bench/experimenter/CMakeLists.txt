# Supervisor benchmark: many episodes of a trivial worker.
add_executable(bench_experimenter bench_experimenter.cpp)
target_link_libraries(bench_experimenter PRIVATE autoexp::experimenter)
