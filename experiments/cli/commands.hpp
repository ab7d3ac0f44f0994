// commands.hpp: each subcommand of the arcbench program registers itself on the application.
#pragma once

#include <CLI/CLI.hpp>

namespace arcbench::cli {

void add_eval_command(CLI::App& app);
void add_length_command(CLI::App& app);
void add_invert_command(CLI::App& app);
void add_animate_command(CLI::App& app);
void add_run_commands(CLI::App& app);
void add_score_command(CLI::App& app);
void add_devices_command(CLI::App& app);

}  // namespace arcbench::cli
