// loft-cli: the headless face of the Loft core. Dispatches to the registered subcommands.
#include "Args.h"
#include "CommandRegistry.h"
#include "util/InputError.h"

#include <exception>
#include <iostream>

namespace loft::cli {

std::map<std::string, Command>& commandRegistry()
{
    static std::map<std::string, Command> registry;
    return registry;
}

static void printUsage(std::ostream& out)
{
    out << "Usage: loft-cli COMMAND [OPTIONS]\n\nCommands:\n";
    for (const auto& [name, cmd] : commandRegistry())
        out << "  " << name << std::string(name.size() < 14 ? 14 - name.size() : 1, ' ')
            << cmd.summary << "\n";
    out << "\nRun 'loft-cli COMMAND --help' for a command's options.\n"
           "Exit status: 0 success, 1 flight could not be simulated, 2 bad usage or input.\n";
}

} // namespace loft::cli

int main(int argc, char** argv)
{
    using namespace loft::cli;
    std::ios::sync_with_stdio(false);
    if (argc < 2) {
        printUsage(std::cerr);
        return BadInput;
    }
    const std::string name = argv[1];
    if (name == "--help" || name == "-h" || name == "help") {
        printUsage(std::cout);
        return Ok;
    }
    if (name == "--version") {
        std::cout << "loft-cli " LOFT_VERSION "\n";
        return Ok;
    }
    auto it = commandRegistry().find(name);
    if (it == commandRegistry().end()) {
        std::cerr << "loft-cli: unknown command '" << name << "'\n";
        printUsage(std::cerr);
        return BadInput;
    }
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
        return it->second.run(args, std::cout, std::cerr);
    } catch (const UsageError& e) {
        std::cerr << "loft-cli " << name << ": " << e.what() << "\n";
        return BadInput;
    } catch (const loft::InputError& e) {
        std::cerr << "loft-cli " << name << ": " << e.what() << "\n";
        return BadInput;
    } catch (const std::exception& e) {
        std::cerr << "loft-cli " << name << ": internal error: " << e.what() << "\n";
        return FlightFailed;
    }
}
