// Main.cpp: the command dispatch shared by the abinitio tool and students' programs.
#include "abinitio/Main.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "abinitio/ToolCommands.h"

namespace abinitio {

namespace {

std::string &Name() {
    static std::string name = "abinitio";
    return name;
}

// Commands added by the program (function-local, so registration order does not matter).
std::vector<CommandInfo> &Extra() {
    static std::vector<CommandInfo> commands;
    return commands;
}

// The usage text: the built-in commands, then those the program registered.
std::string Usage() {
    std::string text =
        "usage: abinitio COMMAND [options]\n"
        "\n"
        "commands:\n"
        "  list                         the demos: id, chapter, book section, title, variants\n"
        "  run [ID] [--variant V]       open a window on a demo (PageUp/PageDown: other demos)\n"
        "  render ID --out FILE.png     render a demo headless (--size WxH --time T --variant V --events "
        "SCRIPT)\n"
        "  gallery [--out DIR]          render every demo and variant into DIR/index.html\n"
        "  gallery --sheet FILE.png     every demo's default picture, labelled, in one PNG grid\n"
        "  view FILE [--out FILE.png]   a mesh (OBJ or STL) in a window, or rendered to a PNG\n"
        "  info                         OpenGL vendor, renderer, versions, profile and limits\n";
    for (const CommandInfo &c : Extra()) text += "  " + c.usage + "\n";
    text += "\n'abinitio COMMAND --help' describes each command.\n";
    return text;
}

// text with "abinitio " replaced by the program's name.
std::string Named(const std::string &text) {
    if (Name() == "abinitio") return text;
    std::string out;
    size_t from = 0;
    for (size_t at; (at = text.find("abinitio ", from)) != std::string::npos; from = at + 9)
        out += text.substr(from, at - from) + Name() + " ";
    return out + text.substr(from);
}

}  // namespace

const std::string &ProgramName() { return Name(); }

void PrintHelp(const char *text) { std::puts(Named(text).c_str()); }

CommandRegistrar::CommandRegistrar(CommandInfo info) { Extra().push_back(std::move(info)); }

int Main(int argc, char **argv) {
    if (argc > 0 && argv[0] && *argv[0]) {
        const char *slash = std::strrchr(argv[0], '/');
        Name() = slash ? slash + 1 : argv[0];
    }
    std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::fputs(Named(Usage()).c_str(), args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    std::string command = args[0];
    args.erase(args.begin());
    if (command == "list") return tool::List(args);
    if (command == "run") return tool::Run(args);
    if (command == "render") return tool::Render(args);
    if (command == "gallery") return tool::Gallery(args);
    if (command == "info") return tool::Info(args);
    if (command == "view") return tool::View(args);
    for (const CommandInfo &c : Extra())
        if (c.name == command) return c.run(args);
    std::fprintf(stderr, "%s: unknown command '%s'\n\n%s", Name().c_str(), command.c_str(),
                 Named(Usage()).c_str());
    return 2;
}

}  // namespace abinitio
