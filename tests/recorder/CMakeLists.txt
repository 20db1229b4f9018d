# Recorder tests: one Catch2 binary (recorder_tests).
file(GLOB recorder_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
autoexp_add_test(recorder_tests SOURCES ${recorder_test_sources} LIBS autoexp::recorder)
