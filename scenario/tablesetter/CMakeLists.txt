# tablesetter — the episode worker: task lists, sampled problems, scene rendering (and, later,
# running an episode).
file(GLOB tablesetter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tablesetter ${tablesetter_sources})
target_link_libraries(tablesetter PRIVATE autoexp::scenario_world autoexp::scenario_knowledge
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
# the `run` sub-command (scenario/plans)
target_link_libraries(tablesetter PRIVATE autoexp::scenario_plans)
