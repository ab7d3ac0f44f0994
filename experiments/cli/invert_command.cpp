#include "commands.hpp"
namespace arcbench::cli {
void add_invert_command(CLI::App&) {}
}
