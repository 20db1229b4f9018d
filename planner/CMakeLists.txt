# autoexp::planner — see DESIGN.md for what this folder owns.
file(GLOB planner_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(autoexp_planner STATIC ${planner_sources})
add_library(autoexp::planner ALIAS autoexp_planner)
target_include_directories(autoexp_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_planner PUBLIC autoexp::build_info)
# learners/random.h is the project's seeded generator (IK restarts, sampling, shortcuts).
target_link_libraries(autoexp_planner PUBLIC mujoco::mujoco autoexp::ompl Eigen3::Eigen fmt::fmt yaml-cpp autoexp::learners)
