# The browser replay (docs/replay.md): replay/src/*.js with three.js, bundled
# by esbuild into <build>/replay/replay.js at build time; naobox run inlines
# it into each replay.html, which then opens from the file system with no
# server. The packages come from the npm registry into replay/node_modules
# (scripts/setup runs npm ci); without them naobox builds and runs, and says
# that it writes no replay.
set(_node_modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
set(_esbuild ${_node_modules}/.bin/esbuild)
# Configure again once npm has installed them.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_node_modules}/.package-lock.json)
if(NOT EXISTS ${_esbuild} OR NOT EXISTS ${_node_modules}/three/package.json)
  message(WARNING "replay/node_modules is missing (scripts/setup installs it; or run npm ci in replay/): "
                  "naobox run will write no replay.html")
  return()
endif()

file(GLOB _replay_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.js)
set(NAOBOX_REPLAY_BUNDLE ${CMAKE_BINARY_DIR}/replay/replay.js CACHE INTERNAL "the built replay script")
add_custom_command(
  OUTPUT ${NAOBOX_REPLAY_BUNDLE}
  COMMAND ${_esbuild} ${CMAKE_CURRENT_SOURCE_DIR}/src/replay.js --bundle --minify --format=iife
          --target=es2020 --legal-comments=eof --log-level=warning --outfile=${NAOBOX_REPLAY_BUNDLE}
  DEPENDS ${_replay_sources} ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
  COMMENT "replay: bundling replay.js (three.js, esbuild)"
  VERBATIM)
add_custom_target(naobox_replay ALL DEPENDS ${NAOBOX_REPLAY_BUNDLE})
install(FILES ${NAOBOX_REPLAY_BUNDLE} DESTINATION ${NAOBOX_INSTALL_DATADIR}/replay)
