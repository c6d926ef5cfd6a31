# A project outside naobox, built against the installed package by
# tests/package/install_test.sh: what docs/library.md tells users to write.
cmake_minimum_required(VERSION 3.25)
project(naobox_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(naobox 0.1 REQUIRED)

add_executable(short_fight main.cc)
target_link_libraries(short_fight PRIVATE naobox::scenarios)
