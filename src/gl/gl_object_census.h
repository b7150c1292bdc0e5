#pragma once

namespace radlab {

// How many GL objects of each kind are alive in the current context, for leak tests (the soak
// test reloads a scene a hundred times and expects these to stay put).
struct GlObjectCensus {
  int buffers = 0;
  int textures = 0;
  int framebuffers = 0;
  int renderbuffers = 0;
  int vertex_arrays = 0;
  int programs = 0;
  int shaders = 0;
  int queries = 0;

  int total() const {
    return buffers + textures + framebuffers + renderbuffers + vertex_arrays + programs + shaders +
           queries;
  }
  bool operator==(const GlObjectCensus&) const = default;
};

// Probes names 1..max_name with glIs*: GL hands out small names and reuses freed ones, so a
// leak shows up as a name that stays taken. Needs a current context.
GlObjectCensus count_gl_objects(unsigned max_name = 4096);

}  // namespace radlab
