# Supervisor tests: parser, matchers, variance, seeds, real child processes, campaigns.
autoexp_add_test(experimenter_test
  SOURCES parser_test.cpp matcher_test.cpp variance_test.cpp episode_runner_test.cpp
          campaign_test.cpp test_support.cpp
  LIBS autoexp::experimenter)
# The kill/resume tests run the real `autoexp` program.
add_dependencies(experimenter_test autoexp)
