# autoexp::experimenter — the supervisor library — and the `autoexp` command-line program.
file(GLOB experimenter_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/internal/*.cpp)
list(REMOVE_ITEM experimenter_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(autoexp_experimenter STATIC ${experimenter_sources})
add_library(autoexp::experimenter ALIAS autoexp_experimenter)
target_include_directories(autoexp_experimenter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(autoexp_experimenter
  PUBLIC autoexp::recorder autoexp::learners autoexp::build_info
         yaml-cpp nlohmann_json::nlohmann_json CLI11::CLI11 SQLite::SQLite3
  PRIVATE autoexp::boost_process PkgConfig::LIBGIT2 spdlog::spdlog fmt::fmt
          mujoco::mujoco OpenSSL::Crypto)
target_include_directories(autoexp_experimenter SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
autoexp_embed_text(autoexp_experimenter ${CMAKE_CURRENT_SOURCE_DIR}/schema.sql
  autoexp::experimenter kSupervisorSchemaSql)

add_executable(autoexp main.cpp)
target_link_libraries(autoexp PRIVATE autoexp::experimenter autoexp::recorder autoexp::learners)
