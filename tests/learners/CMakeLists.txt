# Tests of autoexp::learners: ARFF, J48/REPTree parity with Weka 3.6.14, MMVG, model files, CLI.
file(GLOB learners_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
autoexp_add_test(learners_tests SOURCES ${learners_test_sources} LIBS autoexp::learners)
