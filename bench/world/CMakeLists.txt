# bench_world_step: mj_step throughput of the kitchen with the robot moving.
add_executable(bench_world_step bench_world_step.cpp)
target_link_libraries(bench_world_step PRIVATE autoexp::scenario_world autoexp::scenario_knowledge fmt::fmt)
