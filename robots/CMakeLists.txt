# The URDF is checked with expat (bounded depth, no DOCTYPE, element
# positions for messages) before urdfdom parses it. tinyxml (v1), what urdfdom
# itself parses with, reads the <transmission> elements urdfdom skips.
find_package(EXPAT REQUIRED)
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
# A target rather than a path, so that the installed package finds it anew
# (cmake/naoboxConfig.cmake.in makes the same one).
add_library(naobox::tinyxml UNKNOWN IMPORTED)
set_target_properties(naobox::tinyxml PROPERTIES IMPORTED_LOCATION ${TINYXML_LIBRARY})

naobox_module(robots
  SOURCES robot_model.cc urdf_xml.cc kinematics.cc dynamics.cc poses.cc summary.cc rigid_bodies.cc trajectory.cc
  PUBLIC_DEPS Eigen3::Eigen naobox::input
  PRIVATE_DEPS urdfdom::urdfdom_model EXPAT::EXPAT naobox::tinyxml)
target_include_directories(naobox_robots SYSTEM PRIVATE ${TINYXML_INCLUDE_DIR})
target_compile_definitions(naobox_robots PRIVATE TIXML_USE_STL)
add_subdirectory(bullet)

install(FILES nao/nao.urdf DESTINATION ${NAOBOX_INSTALL_DATADIR}/robots/nao)
