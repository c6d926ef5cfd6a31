find_package(GTest REQUIRED)
include(GoogleTest)

# naobox_test(<name> SOURCES ... LIBS ...)
# One GoogleTest executable per module; every TEST is registered with CTest.
function(naobox_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${NAOBOX_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE NAOBOX_SOURCE_DIR="${NAOBOX_SOURCE_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${NAOBOX_SOURCE_DIR}
                       DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(module robots planner arena render scenarios)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(NAOBOX_BUILD_BENCH)
  add_subdirectory(bench)
endif()
