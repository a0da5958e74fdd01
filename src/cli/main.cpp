// The rastray command: compare, render, diff, view (and more as they are added).
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <vector>

#include "cli/commands.h"
#include "cli/interrupt.h"
#include "cli/standard_output.h"
#include "common/util/errors.h"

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
    std::string message = e.what();
    for (char& c : message)
      if (c == '\n') c = ' ';
    std::cerr << "rastray: " << message << "\n";
    return 2;
  }
  try {
    for (auto& command : commands) {
      int status = command();
      if (status < 0) continue;
      // Results printed to a stdout that could not take them (a full disk, /dev/full) are lost: a failure.
      if (std::string problem = rastray::cli::standard_output_problem(); !problem.empty()) {
        std::cerr << "rastray: standard output could not be written (" << problem << "): what it shows is incomplete\n";
        return 1;
      }
      return status;
    }
  } catch (const rastray::InputError& e) {
    std::cerr << "rastray: " << e.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "rastray: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "rastray: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
