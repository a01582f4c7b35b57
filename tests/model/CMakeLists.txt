vigil_add_test(model_test problem_test.cc trajectory_test.cc)
