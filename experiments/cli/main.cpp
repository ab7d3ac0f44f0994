// main.cpp: the arcbench program.  Subcommands live in their own files (eval_command.cpp, ...).
// Exit codes: 0 success, 2 bad input (a malformed file or option) or a GPU set-up or run failure,
// 1 anything else.
#include <cstdio>
#include <exception>
#include <iostream>
#include <new>

#include "arcbench/gpu/vulkan_context.hpp"
#include "arcbench/input_limits.hpp"
#include "arcbench/reference.hpp"
#include "arcbench_provenance.hpp"
#include "arcbench/input_error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"arcbench: arclength of parametric cubics, measured against 50-digit references", "arcbench"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("arcbench ") + ARCBENCH_VERSION + " (revision " + ARCBENCH_GIT_REVISION +
                                          (ARCBENCH_GIT_DIRTY ? ", with uncommitted changes" : "") + "; " + ARCBENCH_COMPILER + ")");
    arcbench::cli::add_eval_command(app);
    arcbench::cli::add_length_command(app);
    arcbench::cli::add_invert_command(app);
    arcbench::cli::add_animate_command(app);
    arcbench::cli::add_run_commands(app);
    arcbench::cli::add_score_command(app);
    arcbench::cli::add_devices_command(app);
    if (argc == 1) {
        std::cout << app.help();
        return 0;
    }
    if (argv[1][0] != '-') {
        bool known = false;
        std::string names;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
            known = known || sub->get_name() == argv[1];
            names += (names.empty() ? "" : ", ") + sub->get_name();
        }
        if (!known) {
            std::cerr << "arcbench: unknown subcommand '" << argv[1] << "' (expected one of: " << names << ")\n";
            return arcbench::exit_code_bad_input;
        }
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "arcbench: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const arcbench::gpu::gpu_error& e) {
        // No device, no float64, a failed pipeline, out of memory, a lost device: exit code 2.
        std::cout.flush();
        std::cerr << "arcbench: GPU backend: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const arcbench::reference_error& e) {
        std::cout.flush();
        std::cerr << "arcbench: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const arcbench::input_error& e) {
        std::cout.flush();
        std::cerr << "arcbench: " << e.what() << "\n";
        return arcbench::exit_code_bad_input;
    } catch (const std::bad_alloc&) {
        // Every size an input can set is checked first (input_limits.hpp); memory can still run
        // out when several sizes are large together, or when other programs take it meanwhile.
        std::cout.flush();
        std::cerr << "arcbench: out of memory: the input needs more memory than this machine has now; use fewer or "
                     "smaller items (the size limits are in docs/file-formats.md)\n";
        return arcbench::exit_code_bad_input;
    } catch (const std::exception& e) {
        std::cout.flush();
        std::cerr << "arcbench: internal error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
