# autoexp::scenario_plans — the plan language (plans, designators, contexts, failures, failure
# taxonomy, lazy solutions, decision sources) and the table-setting plans and episode on top of
# the world and the process modules.
file(GLOB plans_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(autoexp_scenario_plans STATIC ${plans_sources})
add_library(autoexp::scenario_plans ALIAS autoexp_scenario_plans)
target_include_directories(autoexp_scenario_plans PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_scenario_plans
  PUBLIC autoexp::recorder autoexp::scenario_knowledge autoexp::scenario_world
         autoexp::scenario_process autoexp::planner autoexp::learners autoexp::build_info
         nlohmann_json::nlohmann_json SQLite::SQLite3
  PRIVATE fmt::fmt)
