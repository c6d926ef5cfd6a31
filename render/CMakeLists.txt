# The off-screen renderer: OSMesa (llvmpipe), libpng and fpng stay private;
# the public headers need only Eigen (scene poses).
naobox_module(render
  SOURCES
    camera.cc
    font.cc
    frame_pipeline.cc
    gl_functions.cc
    look.cc
    meshes.cc
    overlay.cc
    png_writer.cc
    renderer.cc
    third_party/fpng/fpng.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::OSMESA PNG::PNG Threads::Threads)

# fpng is third-party code, built as its author says (fpng.cpp's header):
# -fno-strict-aliasing, and on x86-64 SSE4.1 and PCLMUL for its CRC-32 and
# Adler-32 (chosen at run time by fpng_init; every x86-64 CPU since ~2010 has
# both). Aligned loads only, so that UBSan builds stay quiet (~0.05 ms a frame).
# Our warnings are not its author's: -w.
set(fpng_options -w -fno-strict-aliasing)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  list(APPEND fpng_options -msse4.1 -mpclmul)
else()
  set_property(SOURCE third_party/fpng/fpng.cpp APPEND PROPERTY COMPILE_DEFINITIONS FPNG_NO_SSE=1)
endif()
set_property(SOURCE third_party/fpng/fpng.cpp APPEND PROPERTY COMPILE_DEFINITIONS FPNG_USE_UNALIGNED_LOADS=0)
set_property(SOURCE third_party/fpng/fpng.cpp APPEND PROPERTY COMPILE_OPTIONS ${fpng_options})
