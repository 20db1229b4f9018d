# planner tests: one Catch2 binary over the stand-in kitchen in testdata/.
file(GLOB planner_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
autoexp_add_test(planner_tests SOURCES ${planner_test_sources} LIBS autoexp::planner)
