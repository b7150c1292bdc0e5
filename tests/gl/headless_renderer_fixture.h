#pragma once

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl/headless_renderer.h"

namespace radlab::testing {

// One headless renderer (its OSMesa context, shaders and targets) for a whole test suite: a
// suite's fixture derives from this and draws with renderer_. No context is not a skip: the GL
// tests must run wherever radlab's tests run.
class HeadlessRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      renderer_ = new HeadlessRenderer();
    } catch (const Error& e) {
      FAIL() << "cannot create an OSMesa OpenGL 4.5 core context: " << e.what();
    }
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(renderer_, nullptr) << "no OSMesa context"; }

  static inline HeadlessRenderer* renderer_ = nullptr;
};

}  // namespace radlab::testing
