#include "gl_functions.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

namespace naobox::render::internal {

void LoadGlFunctions(GlFunctions* gl) {
  // OSMesaGetProcAddress returns a generic function pointer; each entry is
  // cast back to its own prototype, as the GL loading convention requires.
#define NAOBOX_GL_LOAD(type, name)                                                       \
  gl->name = reinterpret_cast<type>(OSMesaGetProcAddress("gl" #name));                   \
  if (gl->name == nullptr) {                                                             \
    throw std::runtime_error("OSMesa renderer: OpenGL function gl" #name " is missing"); \
  }
  NAOBOX_GL_FUNCTIONS(NAOBOX_GL_LOAD)
#undef NAOBOX_GL_LOAD
}

}  // namespace naobox::render::internal
