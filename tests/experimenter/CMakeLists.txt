# Supervisor tests: parser, matchers, variance, seeds, real child processes, campaigns.
autoexp_add_test(experimenter_test
  SOURCES parser_test.cpp matcher_test.cpp variance_test.cpp episode_runner_test.cpp
          campaign_test.cpp ingest_test.cpp model_schedule_test.cpp test_support.cpp
          report_test.cpp replay_test.cpp ask_test.cpp campaign_export_test.cpp
          learning_curve_test.cpp
          morning_support.cpp
  LIBS autoexp::experimenter PNG::PNG)
# A worker that writes a real episode.db (through the recorder) for the ingest tests.
add_executable(em_worker em_worker.cpp)
target_link_libraries(em_worker PRIVATE autoexp::recorder)
# The deterministic table-setting-like worker of the report/ask/replay/export tests.
add_executable(morning_worker morning_worker.cpp)
target_link_libraries(morning_worker PRIVATE autoexp::recorder autoexp::learners PNG::PNG)
# The kill/resume tests run the real `autoexp` program.
add_dependencies(experimenter_test autoexp em_worker morning_worker)

# The Slurm backend against a real single-node Slurm: the fixture starts and stops it.
autoexp_add_test(experimenter_slurm_test
  SOURCES slurm_test.cpp test_support.cpp
  LIBS autoexp::experimenter
  PROPERTIES FIXTURES_REQUIRED slurm RESOURCE_LOCK slurm TIMEOUT 300)
add_dependencies(experimenter_slurm_test autoexp)
add_test(NAME slurm_local_start COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local start)
add_test(NAME slurm_local_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local stop)
set_tests_properties(slurm_local_start PROPERTIES FIXTURES_SETUP slurm)
set_tests_properties(slurm_local_stop PROPERTIES FIXTURES_CLEANUP slurm)
