#pragma once
// The CLI tests' one way to run the radlab executable as a script would: no display, the exit
// code, stdout and stderr, and how long it took.
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <unistd.h>

namespace radlab::testing {

struct CommandRun {
  int exit_code = -1;
  std::string output;  // stdout, then stderr
  std::string errors;  // stderr alone
  double seconds = 0.0;
};

inline CommandRun run_radlab(const std::string& arguments) {
  // stderr apart from stdout, through a file (the test's own folder is not ours to clear).
  const std::string err =
      (std::filesystem::temp_directory_path() / ("radlab-cli-" + std::to_string(getpid())))
          .string();
  // No display: render must never need one. Under the sanitizer build, LeakSanitizer must not
  // add its list of used suppressions to the one-line errors the tests count.
  const std::string command =
      "env -u DISPLAY -u WAYLAND_DISPLAY "
      "LSAN_OPTIONS=\"${LSAN_OPTIONS}:print_suppressions=0\" " RADLAB_BINARY " " +
      arguments + " 2>" + err;
  CommandRun run;
  const auto start = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  while (pipe && std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pipe ? pclose(pipe) : -1;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err.c_str(), "r")) {
    while (std::fgets(buffer.data(), buffer.size(), f)) run.errors += buffer.data();
    std::fclose(f);
  }
  std::filesystem::remove(err);
  run.output += run.errors;
  return run;
}

inline const std::string kCornell = RADLAB_ASSETS_DIR "/cornell_box.gltf";

}  // namespace radlab::testing
