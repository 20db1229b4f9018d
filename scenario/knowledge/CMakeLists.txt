# autoexp::scenario_knowledge — the knowledge base (YAML in this folder) and its query API.
file(GLOB knowledge_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(autoexp_scenario_knowledge STATIC ${knowledge_sources})
add_library(autoexp::scenario_knowledge ALIAS autoexp_scenario_knowledge)
target_include_directories(autoexp_scenario_knowledge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_scenario_knowledge
  PUBLIC autoexp::build_info
  PRIVATE yaml-cpp fmt::fmt)
