naobox_module(arena
  SOURCES arena.cc servo.cc
  PUBLIC_DEPS naobox::robots
  PRIVATE_DEPS naobox::bullet_shapes PkgConfig::BULLET)
