#pragma once

#include <gtest/gtest.h>

#include "core/error.h"
#include "gl/gl_context.h"

namespace radlab::testing {

// One headless OSMesa context for a whole test suite (creating one costs more than most
// tests): a suite's fixture derives from this and every test starts with the context current.
class GlContextTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    try {
      context_ = create_headless_context().release();
    } catch (const Error& e) {
      FAIL() << "cannot create an OSMesa OpenGL 4.5 core context: " << e.what();
    }
  }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  void SetUp() override { ASSERT_NE(context_, nullptr); }

 private:
  static inline GlContext* context_ = nullptr;
};

}  // namespace radlab::testing
