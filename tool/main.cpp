// abinitio: lists, runs, renders and checks the book's demos, and reports the machine's OpenGL.
// Exit codes: 0 success, 1 failure while doing the work, 2 bad command line.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "Bench.h"
#include "Commands.h"

namespace {

const char *usage =
    "usage: abinitio COMMAND [options]\n"
    "\n"
    "commands:\n"
    "  list                         the demos: id, chapter, book section, title, variants\n"
    "  run [ID] [--variant V]       open a window on a demo (PageUp/PageDown: other demos)\n"
    "  render ID --out FILE.png     render a demo headless (--size WxH --time T --variant V --events "
    "SCRIPT)\n"
    "  gallery [--out DIR]          render every demo and variant into DIR/index.html\n"
    "  view FILE [--out FILE.png]   a mesh (OBJ or STL) in a window, or rendered to a PNG\n"
    "  info                         OpenGL vendor, renderer, versions, profile and limits\n"
    "  bench [ID...] [--json]       frame times of demos rendered headless (--size WxH --frames N)\n"
    "\n"
    "'abinitio COMMAND --help' describes each command.\n";

}  // namespace

int main(int argc, char **argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::fputs(usage, args.empty() ? stderr : stdout);
        return args.empty() ? 2 : 0;
    }
    std::string command = args[0];
    args.erase(args.begin());
    if (command == "list") return abinitio::tool::List(args);
    if (command == "run") return abinitio::tool::Run(args);
    if (command == "render") return abinitio::tool::Render(args);
    if (command == "gallery") return abinitio::tool::Gallery(args);
    if (command == "info") return abinitio::tool::Info(args);
    if (command == "view") return abinitio::tool::View(args);
    if (command == "bench") return abinitio::tool::Bench(args);
    std::fprintf(stderr, "abinitio: unknown command '%s'\n\n%s", command.c_str(), usage);
    return 2;
}
