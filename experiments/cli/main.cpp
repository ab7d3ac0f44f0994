// main.cpp: the arcbench program.  Subcommands live in their own files (eval_command.cpp, ...).
// Exit codes: 0 success, 2 bad input (a malformed file or option) or a GPU set-up or run failure,
// 1 anything else.
#include <cstdio>
#include <exception>
#include <iostream>

#include "arcbench/gpu/vulkan_context.hpp"
#include "arcbench/input_error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"arcbench: arclength of parametric cubics, measured against 50-digit references"};
    app.require_subcommand(1);
    arcbench::cli::add_eval_command(app);
    arcbench::cli::add_length_command(app);
    arcbench::cli::add_invert_command(app);
    arcbench::cli::add_animate_command(app);
    arcbench::cli::add_run_commands(app);
    arcbench::cli::add_devices_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "arcbench: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const arcbench::gpu::gpu_error& e) {
        // No device, no float64, a failed pipeline, out of memory, a lost device: exit code 2.
        std::cout.flush();
        std::cerr << "arcbench: GPU backend: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const arcbench::input_error& e) {
        std::cout.flush();
        std::cerr << "arcbench: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "arcbench: internal error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
