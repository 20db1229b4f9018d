# Tests of the knowledge base (scenario/knowledge).
autoexp_add_test(scenario_knowledge_test
  SOURCES knowledge_test.cpp knowledge_model_test.cpp
  LIBS autoexp::scenario_knowledge mujoco::mujoco)
