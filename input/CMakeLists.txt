naobox_module(input
  SOURCES input_file.cc utf8.cc diagnostic.cc
  PRIVATE_DEPS utf8::cpp)
