# Internal helper library: Bullet shapes from a RobotModel, shared by the
# physics and the planner (one source of geometry).
add_library(naobox_bullet_shapes STATIC shapes.cc)
add_library(naobox::bullet_shapes ALIAS naobox_bullet_shapes)
target_include_directories(naobox_bullet_shapes PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_options(naobox_bullet_shapes PRIVATE ${NAOBOX_WARNINGS})
target_link_libraries(naobox_bullet_shapes PUBLIC naobox::robots PkgConfig::BULLET)
# Installed without its headers: the static arena and planner libraries link it.
set_target_properties(naobox_bullet_shapes PROPERTIES EXPORT_NAME bullet_shapes)
install(TARGETS naobox_bullet_shapes EXPORT naoboxTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
