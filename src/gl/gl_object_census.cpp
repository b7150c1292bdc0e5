#include "gl/gl_object_census.h"

#include "gl/gl_api.h"

namespace radlab {

GlObjectCensus count_gl_objects(unsigned max_name) {
  GlObjectCensus c;
  for (GLuint name = 1; name <= max_name; ++name) {
    c.buffers += glIsBuffer(name) == GL_TRUE;
    c.textures += glIsTexture(name) == GL_TRUE;
    c.framebuffers += glIsFramebuffer(name) == GL_TRUE;
    c.renderbuffers += glIsRenderbuffer(name) == GL_TRUE;
    c.vertex_arrays += glIsVertexArray(name) == GL_TRUE;
    c.programs += glIsProgram(name) == GL_TRUE;
    c.shaders += glIsShader(name) == GL_TRUE;
    c.queries += glIsQuery(name) == GL_TRUE;
  }
  return c;
}

}  // namespace radlab
