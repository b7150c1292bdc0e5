#pragma once

// The GL function table (glad). Included only by src/gl files.
#include <glad/gl.h>

#include <string>

namespace radlab {

// In debug builds, checks glGetError after a pass and aborts with the pass's name; in release
// builds it compiles to nothing, so hot paths pay nothing.
void check_gl_errors(const char* where);

}  // namespace radlab

#ifdef NDEBUG
#define RADLAB_CHECK_GL(where) ((void)0)
#else
#define RADLAB_CHECK_GL(where) ::radlab::check_gl_errors(where)
#endif
