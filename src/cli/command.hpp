// The CLI's subcommands: each registers its options and returns how to run it.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

struct Command {
  CLI::App* app;               // the subcommand, to see whether it was chosen
  std::function<int()> run;    // returns the exit code; throws htloops::Error
};

// Whether glibc backs the heap with transparent huge pages (main.cpp sets its tunable).
bool huge_pages_in_use();

Command add_loops_command(CLI::App& app);
Command add_classify_command(CLI::App& app);
Command add_features_command(CLI::App& app);
Command add_render_command(CLI::App& app);
Command add_view_command(CLI::App& app);
Command add_simplify_command(CLI::App& app);
Command add_repair_command(CLI::App& app);
