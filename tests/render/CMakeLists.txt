# libpng is linked directly so that the tests read PNGs back independently of
# the writer under test.
naobox_test(render_test
  SOURCES camera_test.cc renderer_test.cc png_writer_test.cc overlay_test.cc labels_test.cc
          frame_pipeline_test.cc
  LIBS naobox::render PNG::PNG)
# overlay_test reaches the render module's internal label placement.
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/render)
