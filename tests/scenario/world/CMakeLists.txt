# Tests of the simulated world (scenario/world).
autoexp_add_test(scenario_world_test
  SOURCES world_test.cpp task_sampler_test.cpp scene_sampler_test.cpp perception_test.cpp render_test.cpp
          tablesetter_cli_test.cpp
  LIBS autoexp::scenario_world PNG::PNG)
# the CLI tests run the real tablesetter program
add_dependencies(scenario_world_test tablesetter)
