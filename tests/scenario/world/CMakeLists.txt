# Tests of the simulated world (scenario/world).
autoexp_add_test(scenario_world_test
  SOURCES world_test.cpp task_sampler_test.cpp
  LIBS autoexp::scenario_world)
