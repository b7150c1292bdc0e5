// The environment tests/CMakeLists.txt gives every test reaches the GoogleTest executables:
// each NAME=VALUE entry of RADLAB_TEST_ENVIRONMENT is set, whole. Without it the sanitized
// build runs without its ASAN_OPTIONS, and a passing GL test can fail in the leak check at
// exit (see the comment on RADLAB_ASAN_OPTIONS there).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace radlab::test_environment_test {
namespace {

std::vector<std::string> expected_entries() {
  std::vector<std::string> entries;
  std::istringstream joined(RADLAB_TEST_ENVIRONMENT_ENTRIES);
  for (std::string entry; std::getline(joined, entry, '|');)
    if (!entry.empty()) entries.push_back(entry);
  return entries;
}

TEST(TestEnvironment, NamesTheSanitizersOptions) {
  const std::string joined = RADLAB_TEST_ENVIRONMENT_ENTRIES;
  EXPECT_NE(joined.find("ASAN_OPTIONS=intercept_tls_get_addr=0"), std::string::npos);
  EXPECT_NE(joined.find("LSAN_OPTIONS=suppressions="), std::string::npos);
  EXPECT_GE(expected_entries().size(), 3u);
}

TEST(TestEnvironment, EveryEntryReachesTheTest) {
  for (const std::string& entry : expected_entries()) {
    const auto equals = entry.find('=');
    ASSERT_NE(equals, std::string::npos) << entry;
    const std::string name = entry.substr(0, equals);
    const char* value = std::getenv(name.c_str());
    ASSERT_NE(value, nullptr) << name << " is not set in the test's environment";
    EXPECT_EQ(std::string(value), entry.substr(equals + 1)) << name;
  }
}

}  // namespace
}  // namespace radlab::test_environment_test
