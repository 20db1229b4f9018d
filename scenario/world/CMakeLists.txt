# autoexp::scenario_world — the simulated kitchen: scene construction from the task variance,
# task sampler, simulated perception and camera rendering.
file(GLOB world_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(autoexp_scenario_world STATIC ${world_sources})
add_library(autoexp::scenario_world ALIAS autoexp_scenario_world)
target_include_directories(autoexp_scenario_world PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_scenario_world
  PUBLIC autoexp::scenario_knowledge autoexp::learners autoexp::build_info mujoco::mujoco
         nlohmann_json::nlohmann_json
  PRIVATE pugixml::pugixml fmt::fmt PNG::PNG OpenGL::EGL OpenGL::GL)
