# Tests of autoexp::learners: ARFF, J48/REPTree parity with Weka 3.6.14, MMVG, model files, CLI.
file(GLOB learners_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
autoexp_add_test(learners_tests SOURCES ${learners_test_sources} LIBS autoexp::learners)
# The experience loop (issue 8): learn, expectation models, choose, prototypical experiences.
file(GLOB learners_experience_sources CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/experience/*_test.cpp)
autoexp_add_test(learners_experience_test SOURCES ${learners_experience_sources}
                 LIBS autoexp::learners)
# The plans' learned experience layer (scenario/plans/learned_experience.h) on models that
# `autoexp learn` wrote: its own binary, so that the learners tests need no scenario code.
if(TARGET autoexp_scenario_plans)
  autoexp_add_test(learners_plans_experience_test
                   SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/experience_plans/learned_experience_test.cpp
                   LIBS autoexp::scenario_plans autoexp::learners)
endif()
