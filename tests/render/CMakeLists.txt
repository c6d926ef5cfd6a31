# libpng is linked directly so that the tests read PNGs back independently of
# the writer under test.
naobox_test(render_test
  SOURCES camera_test.cc renderer_test.cc png_writer_test.cc
  LIBS naobox::render PNG::PNG)
