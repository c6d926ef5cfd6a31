# The report's punch pipeline as pure functions: IK, straight-line and
# potential-field paths, feature waypoints, Bezier timing. Collision checks use
# Bullet's collision module on the physics' own shapes (naobox::bullet_shapes);
# Bullet stays out of the public headers.
naobox_module(planner
  SOURCES ik.cc collision.cc primitive_distance.cc potential_field.cc feature_waypoints.cc timing.cc punch.cc names.cc swing.cc
          whole_body.cc gait.cc momentum_bound.cc rrt_connect.cc time_optimal.cc
  PUBLIC_DEPS naobox::robots
  PRIVATE_DEPS naobox::bullet_shapes)
