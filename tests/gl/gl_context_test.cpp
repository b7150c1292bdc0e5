// The headless context's library is opened on demand, not at the process's start: a process
// that never draws headless (a traced render, a ray-cast solve, the window) does not load Mesa
// and LLVM (30 ms before main() when linked), and HeadlessRendererPreload opens it ahead of use.

#include <dlfcn.h>

#include <cstdlib>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "gl/gl_context.h"
#include "gl/headless_renderer.h"

namespace radlab {
namespace {

bool osmesa_is_loaded() {
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
    if (dlopen(name, RTLD_NOW | RTLD_NOLOAD) != nullptr) return true;  // a reference, never closed
  return false;
}

// In a fresh process of the test binary (the death test's "threadsafe" style starts one), so
// that no earlier test's context has loaded it.
void load_on_demand() {
  if (osmesa_is_loaded()) std::exit(2);       // linked, or loaded at start
  if (gl_context_is_current()) std::exit(3);  // asking must not load it either
  if (osmesa_is_loaded()) std::exit(4);
  HeadlessRendererPreload preload;
  const std::unique_ptr<HeadlessRenderer> renderer = preload.take();
  if (!osmesa_is_loaded()) std::exit(5);
  std::exit(gl_context_is_current() ? 0 : 6);  // made on the preload's thread, current on this
}

TEST(HeadlessGlContext, OpensItsLibraryOnlyWhenAskedTo) {
  const std::string style = GTEST_FLAG_GET(death_test_style);
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(load_on_demand(), testing::ExitedWithCode(0), "");
  GTEST_FLAG_SET(death_test_style, style);  // the binary's other tests keep theirs
}

}  // namespace
}  // namespace radlab
