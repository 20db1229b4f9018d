# Supervisor tests: parser, matchers, variance, seeds, real child processes, campaigns.
autoexp_add_test(experimenter_test
  SOURCES parser_test.cpp matcher_test.cpp variance_test.cpp episode_runner_test.cpp
          campaign_test.cpp ingest_test.cpp test_support.cpp
  LIBS autoexp::experimenter)
# A worker that writes a real episode.db (through the recorder) for the ingest tests.
add_executable(em_worker em_worker.cpp)
target_link_libraries(em_worker PRIVATE autoexp::recorder)
# The kill/resume tests run the real `autoexp` program.
add_dependencies(experimenter_test autoexp em_worker)
