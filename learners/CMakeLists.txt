# autoexp::learners — see DESIGN.md for what this folder owns.
file(GLOB learners_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(autoexp_learners STATIC ${learners_sources})
add_library(autoexp::learners ALIAS autoexp_learners)
target_include_directories(autoexp_learners PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_learners PUBLIC autoexp::build_info)
target_link_libraries(autoexp_learners PUBLIC autoexp::recorder Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt CLI11::CLI11 Threads::Threads)
