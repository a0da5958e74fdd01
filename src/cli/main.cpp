// The rastray command: compare, render, diff, view (and more as they are added).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <vector>

#include "cli/commands.h"
#include "cli/interrupt.h"
#include "cli/standard_output.h"
#include "common/util/errors.h"

namespace {
// Every error goes out as one line, whatever names and values it quotes (a path with a newline in it).
void print_message(const std::string& message) { std::cerr << rastray::one_line("rastray: " + message) << "\n"; }
}  // namespace

int main(int argc, char** argv) {
  rastray::cli::install_interrupt_handler();
  CLI::App app{"rastray: one scene, two loops (rasterizer and raycaster), one diff"};
  app.require_subcommand(1);
  std::vector<rastray::cli::Command> commands = {rastray::cli::add_compare(app), rastray::cli::add_render(app),
                                                 rastray::cli::add_diff(app),    rastray::cli::add_view(app),
                                                 rastray::cli::add_check(app),   rastray::cli::add_accuracy(app),
                                                 rastray::cli::add_step(app),    rastray::cli::add_bench(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A bad command line is bad input: one line, like every other (CLI11 would add "Run with --help ...").
    print_message(e.what());
    return 2;
  }
  try {
    for (auto& command : commands) {
      int status = command();
      if (status < 0) continue;
      // Results printed to a stdout that could not take them (a full disk, /dev/full) are lost: a failure.
      if (std::string problem = rastray::cli::standard_output_problem(); !problem.empty()) {
        print_message("standard output could not be written (" + problem + "): what it shows is incomplete");
        return 1;
      }
      return status;
    }
  } catch (const rastray::InputError& e) {
    print_message(e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "rastray: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    print_message(e.what());
    return 1;
  }
  return 1;
}
