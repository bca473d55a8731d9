// Main.h: the abinitio tool's command line as a library entry point, so a student's own program gets
// `list`, `run`, `render --events`, `gallery`, `view` and `info` on its own demos exactly like the tool:
//     int main(int argc, char **argv) { return abinitio::Main(argc, argv); }
// Exit codes: 0 success, 1 failure while working, 2 bad command line.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace abinitio {

// Runs the command named by argv[1] (list, run, render, gallery, view, info, or one registered with
// ABINITIO_COMMAND) on the demos registered in this program.
int Main(int argc, char **argv);

// The name the program was started by (argv[0] without its folder), for messages; "abinitio" before Main.
const std::string &ProgramName();

// Prints a command's help text, with the word "abinitio " replaced by the program's name.
void PrintHelp(const char *text);

// A command a program adds to Main's set (the tool adds `new`): its name, one line for the usage
// text, and what it runs with the arguments after its name.
struct CommandInfo {
    std::string name, usage;
    std::function<int(const std::vector<std::string> &args)> run;
};

// Registers a command at static-initialisation time; see ABINITIO_COMMAND.
struct CommandRegistrar {
    explicit CommandRegistrar(CommandInfo info);
};

#define ABINITIO_COMMAND(NAME, ...) \
    static ::abinitio::CommandRegistrar abinitio_command_##NAME(::abinitio::CommandInfo __VA_ARGS__)

}  // namespace abinitio
