# The off-screen renderer: OSMesa (llvmpipe) and libpng stay private; the
# public headers need only Eigen (scene poses).
naobox_module(render
  SOURCES
    camera.cc
    font.cc
    gl_functions.cc
    look.cc
    meshes.cc
    overlay.cc
    png_writer.cc
    renderer.cc
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::OSMESA PNG::PNG Threads::Threads)
