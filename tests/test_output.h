#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace radlab::testing {

// A fresh, empty folder under the build's test output folder, named after the running test,
// so a failing test leaves its files behind for a person to look at.
inline std::filesystem::path fresh_output_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::path(RADLAB_TEST_OUTPUT_DIR) /
                              (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace radlab::testing
