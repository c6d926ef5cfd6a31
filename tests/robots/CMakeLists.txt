naobox_test(robots_test
  SOURCES robot_model_test.cc kinematics_test.cc dynamics_test.cc trajectory_test.cc joints_doc_test.cc
  LIBS naobox::robots)
