# bench_plans: seeded table-setting episodes on one core (wall and simulated time, failures).
add_executable(bench_plans bench_plans.cpp)
target_link_libraries(bench_plans PRIVATE autoexp::scenario_plans CLI11::CLI11 fmt::fmt)
