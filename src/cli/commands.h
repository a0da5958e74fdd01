// The rastray subcommands: each registers its options on the app and returns its exit status.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace rastray::cli {

using Command = std::function<int()>;

Command add_compare(CLI::App& app);
Command add_render(CLI::App& app);
Command add_diff(CLI::App& app);
Command add_view(CLI::App& app);
Command add_bench(CLI::App& app);
Command add_check(CLI::App& app);
Command add_accuracy(CLI::App& app);
Command add_step(CLI::App& app);
Command add_lessons(CLI::App& app);
Command add_lesson(CLI::App& app);
Command add_export(CLI::App& app);
Command add_grade(CLI::App& app);

}  // namespace rastray::cli
