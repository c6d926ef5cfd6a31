# Planner unit tests: pure functions, no physics.
naobox_test(planner_test
  SOURCES ik_test.cc collision_test.cc potential_field_test.cc feature_waypoints_test.cc
          timing_test.cc punch_test.cc whole_body_test.cc gait_test.cc momentum_bound_test.cc swing_test.cc
          repertoire_test.cc time_optimal_test.cc
  LIBS naobox::planner)

# The four Table I motions executed in the arena, against stored expectations.
naobox_test(planner_physics_test
  SOURCES table1_physics_test.cc
  LIBS naobox::planner naobox::arena)

# The analytic primitive distances against Bullet's GJK (Bullet in the test only).
naobox_test(primitive_distance_test
  SOURCES primitive_distance_test.cc
  LIBS naobox::planner naobox::bullet_shapes)

# The RRT-Connect planner (its own binary: the trees take a second or two per test).
naobox_test(rrt_connect_test
  SOURCES rrt_connect_test.cc
  LIBS naobox::planner)
