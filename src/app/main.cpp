// radlab: the command-line entry point. Parses once, runs one command, and is the one place
// where radlab::Error becomes "error: SUBJECT: what is wrong" and exit code 1.

#include <cstdio>
#include <exception>

#include "app/bench/bench_command.h"
#include "app/cli_options.h"
#include "app/generate_command.h"
#include "app/render_command.h"
#include "app/solve_command.h"
#include "app/viewer/view_command.h"
#include "core/error.h"

int main(int argc, char** argv) {
  using namespace radlab;
  const ParsedCommandLine parsed = parse_command_line(argc, argv);
  if (std::holds_alternative<std::monostate>(parsed.command)) {
    std::fprintf(parsed.exit_code == 0 ? stdout : stderr, "%s\n", parsed.output.c_str());
    return parsed.exit_code;
  }
  try {
    if (const auto* render = std::get_if<RenderOptions>(&parsed.command))
      return run_render(*render);
    if (const auto* solve = std::get_if<SolveOptions>(&parsed.command)) return run_solve(*solve);
    if (const auto* bench = std::get_if<BenchOptions>(&parsed.command)) return run_bench(*bench);
    if (const auto* generate = std::get_if<GenerateOptions>(&parsed.command))
      return run_generate(*generate);
    return run_view(std::get<ViewOptions>(parsed.command));
  } catch (const Error& e) {
    std::fprintf(stderr, "error: %s: %s\n", printable(e.subject()).c_str(),
                 printable(e.what()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "error: radlab: out of memory\n");
    return 1;
  }
}
