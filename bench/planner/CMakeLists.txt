# planner benchmark: prints IK, arm/base planning and validity-check figures (not a test).
add_executable(planner-bench ${CMAKE_CURRENT_SOURCE_DIR}/planner_bench.cpp)
target_link_libraries(planner-bench PRIVATE autoexp::planner autoexp::build_info)
