# scenario/process tests: one Catch2 binary; the world's kitchen (scenario/models) is the scene.
file(GLOB process_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
autoexp_add_test(scenario_process_tests SOURCES ${process_test_sources} LIBS autoexp::scenario_process)
