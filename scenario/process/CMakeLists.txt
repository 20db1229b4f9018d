# autoexp::scenario_process — the process modules (thesis Table 4.1 primitives) that turn plan
# requests into robot motion in MuJoCo and report thesis failure classes; plus pickplace-demo.
file(GLOB process_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
list(FILTER process_sources EXCLUDE REGEX ".*/pickplace_demo_main\\.cpp$")
add_library(autoexp_scenario_process STATIC ${process_sources})
add_library(autoexp::scenario_process ALIAS autoexp_scenario_process)
target_include_directories(autoexp_scenario_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_scenario_process PUBLIC autoexp::planner autoexp::scenario_knowledge autoexp::scenario_world autoexp::build_info nlohmann_json::nlohmann_json
  mujoco::mujoco Eigen3::Eigen fmt::fmt yaml-cpp PNG::PNG OpenGL::EGL)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pickplace_demo_main.cpp)
  add_executable(pickplace-demo ${CMAKE_CURRENT_SOURCE_DIR}/pickplace_demo_main.cpp)
  target_link_libraries(pickplace-demo PRIVATE autoexp::scenario_process CLI11::CLI11)
endif()
