# Tests of the plan language and the table-setting plans (scenario/plans).
file(GLOB plans_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
autoexp_add_test(scenario_plans_test
  SOURCES ${plans_test_sources}
  LIBS autoexp::scenario_plans)
