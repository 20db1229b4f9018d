# autoexp::recorder — see DESIGN.md for what this folder owns.
file(GLOB recorder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
add_library(autoexp_recorder STATIC ${recorder_sources})
add_library(autoexp::recorder ALIAS autoexp_recorder)
target_include_directories(autoexp_recorder PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_recorder PUBLIC autoexp::build_info)
target_link_libraries(autoexp_recorder PUBLIC SQLite::SQLite3 nlohmann_json::nlohmann_json pugixml::pugixml fmt::fmt CLI11::CLI11 Threads::Threads)
autoexp_embed_text(autoexp_recorder ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql
  autoexp::recorder kSchemaSql)
