// abinitio new DIR [--from DEMO-ID | --book]: writes a student's own project — CMakeLists.txt using
// find_package(abinitio), main.cpp, a README with the two commands that build+run and test it, and
// one test — from templates and demo sources compiled into the tool (tool/templates, demos/).
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "abinitio/Embedded.h"
#include "abinitio/Headless.h"
#include "abinitio/Main.h"
#include "abinitio/ToolOptions.h"

namespace fs = std::filesystem;

namespace abinitio::tool {

namespace {

const char *help =
    "usage: abinitio new DIR [--from DEMO-ID | --book]\n"
    "  writes a project of your own into DIR (new or empty): CMakeLists.txt (find_package(abinitio)),\n"
    "  main.cpp, a test and a README whose two commands build+run and test it.\n"
    "    (no flag)       a minimal abinitio::Demo (a colourful triangle) in demos/, and main.cpp =\n"
    "                    abinitio::Main: the program has list, run, render, gallery like the tool\n"
    "    --from DEMO-ID  the same with that demo's source (and the helpers, shaders and data it uses)\n"
    "                    as the starting point; 'abinitio list' shows the ids\n"
    "    --book          a book-style program: its own main(), a GLFW window, glad.h, GLXtras.h\n"
    "                    (the book's colourful triangle, sec. 4.3)\n"
    "  Nothing is overwritten: a DIR that has files is refused.";

// Prints why `new` cannot go on and returns exit code code.
int Refuse(const std::string &why, int code = 1) {
    std::fprintf(stderr, "%s new: %s\n", ProgramName().c_str(), why.c_str());
    return code;
}

// The embedded text called name, or "" (the build embeds every template and demo file).
std::string Text(const std::string &name) {
    const char *text = EmbeddedText(name);
    return text ? text : "";
}

// text with every @KEY@ replaced by its value.
std::string Fill(std::string text, const std::map<std::string, std::string> &values) {
    for (const auto &[key, value] : values) {
        std::string tag = "@" + key + "@";
        for (size_t at = 0; (at = text.find(tag, at)) != std::string::npos; at += value.size())
            text.replace(at, tag.size(), value);
    }
    return text;
}

// The folder find_package(abinitio) should look in first: the install prefix this tool runs from
// (PREFIX/bin/abinitio), or its build tree (build/abinitio beside abinitio-config.cmake); "" if neither.
std::string PackageHint() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return "";
    fs::path dir = exe.parent_path();
    if (fs::exists(dir / "abinitio-config.cmake", ec)) return dir.string();
    for (const char *lib : {"lib", "lib64", "lib/x86_64-linux-gnu", "lib/aarch64-linux-gnu"})
        if (fs::exists(dir.parent_path() / lib / "cmake/abinitio/abinitio-config.cmake", ec))
            return dir.parent_path().string();
    return "";
}

// A CMake target name from the folder's name: letters, digits and '_' ("my-demo" -> "my_demo").
std::string ProjectName(const fs::path &dir) {
    std::string name = fs::absolute(dir).lexically_normal().filename().string();
    if (name.empty()) name = fs::absolute(dir).lexically_normal().parent_path().filename().string();
    std::string out;
    for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "p_" + out;
    return out;
}

// The embedded source file (e.g. "demos/ch04_triangle.cpp") that registers demo id, or "".
std::string DemoFile(const std::string &id) {
    std::istringstream index(Text("source/index.txt"));
    std::regex registers("\\.id\\s*=\\s*\"" +
                         std::regex_replace(id, std::regex("[.^$|()\\[\\]{}*+?\\\\]"), "\\$&") + "\"");
    for (std::string name; std::getline(index, name);)
        if (name.size() > 4 && name.rfind("demos/", 0) == 0 &&
            name.compare(name.size() - 4, 4, ".cpp") == 0 && name.find('/', 6) == std::string::npos &&
            std::regex_search(Text("source/" + name), registers))
            return name;
    return "";
}

// The files a demo source needs besides the library: the demos/kit headers it includes (and
// theirs), and the shaders and data it names in quotes.
std::set<std::string> Needs(const std::string &file) {
    std::set<std::string> needs;
    std::vector<std::string> todo = {file};
    std::vector<std::string> index;
    std::istringstream lines(Text("source/index.txt"));
    for (std::string name; std::getline(lines, name);) index.push_back(name);
    while (!todo.empty()) {
        std::string text = Text("source/" + todo.back());
        todo.pop_back();
        for (const std::string &name : index) {
            std::string base = fs::path(name).filename().string();
            bool named = false;
            if (name.rfind("demos/kit/", 0) == 0)
                named = text.find("\"kit/" + base + "\"") != std::string::npos;
            else if (name.rfind("demos/shaders/", 0) == 0 || name.rfind("demos/data/", 0) == 0)
                named = text.find("\"" + base + "\"") != std::string::npos;
            if (named && needs.insert(name).second) todo.push_back(name);
        }
    }
    return needs;
}

// Probes for the test of a built-in demo: the colours of a few pixels as this tool renders it at
// 128x128, t = 1 s; empty (the test then checks only that it renders) where there is no OpenGL.
std::string MeasuredProbes(const std::string &id, std::string *note) {
    RenderRequest request;
    request.id = id;
    request.width = request.height = 128;
    request.time = 1;
    RenderResult result;
    std::string error;
    if (!RenderDemo(request, result, &error)) {
        *note = "could not render '" + id + "' here (" + error + "): the test only checks that it renders";
        return "    // none yet: there was no OpenGL where the project was made";
    }
    std::string probes;
    for (auto [x, y] : {std::pair{64, 64}, {32, 32}, {96, 96}, {32, 96}}) {
        const uint8_t *c = result.image.At(x, y);
        char line[160];
        std::snprintf(line, sizeof line,
                      "    {%d, %d, %d, %d, %d, true, \"as when the project was made\"},\n", x, y, c[0], c[1],
                      c[2]);
        probes += line;
    }
    return probes;
}

// Writes text to dir/name (making folders); false with a message on failure.
bool Write(const fs::path &dir, const std::string &name, const std::string &text) {
    fs::path path = dir / name;
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) {
        Refuse("cannot write " + path.string());
        return false;
    }
    return true;
}

int New(const std::vector<std::string> &args) {
    Options o(args, {"--from"}, {"--book"});
    if (!o.error.empty()) return Refuse(o.error + " (see '" + ProgramName() + " new --help')", 2);
    if (o.help) {
        PrintHelp(help);
        return 0;
    }
    if (o.positional.size() != 1) return Refuse("needs exactly one folder (see 'abinitio new --help')", 2);
    if (o.Has("--from") && o.Has("--book")) return Refuse("--from and --book exclude each other", 2);
    if (Text("source/index.txt").empty())
        return Refuse("this program has no project templates (only the abinitio tool has)");

    fs::path dir = o.positional[0];
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        return Refuse(dir.string() + " exists and is not a folder");
    if (fs::is_directory(dir, ec) && !fs::is_empty(dir, ec))
        return Refuse(dir.string() + " is not empty; nothing was written (choose a new folder)");

    std::string project = ProjectName(dir), hint = PackageHint(), note;
    std::map<std::string, std::string> values = {
        {"PROJECT", project},
        {"HINT", hint},
        {"FOUND",
         hint.empty()
             ? "Tell cmake where abinitio is with `-DCMAKE_PREFIX_PATH=/its/prefix` (or its build tree)."
             : "abinitio is looked for first in `" + hint +
                   "`; `-DCMAKE_PREFIX_PATH=/its/prefix` (or its build tree) picks another."}};
    std::map<std::string, std::string> files;  // project-relative name -> text
    if (o.Has("--book")) {
        values["FILE"] = "main.cpp";
        files["main.cpp"] = Fill(Text("template/book.main.cpp"), values);
        files["test.cpp"] = Fill(Text("template/book.test.cpp"), values);
        files["CMakeLists.txt"] = Fill(Text("template/book.CMakeLists.txt"), values);
        files["README.md"] = Fill(Text("template/book.README.md"), values);
    } else {
        std::string demoFile;
        if (o.Has("--from")) {
            std::string id = o.Get("--from");
            demoFile = DemoFile(id);
            if (demoFile.empty())
                return Refuse("unknown demo '" + id + "'; '" + ProgramName() + " list' shows the ids", 2);
            values["ID"] = id;
            values["FILE"] = fs::path(demoFile).filename().string();
            values["PROBES"] = MeasuredProbes(id, &note);
            files[demoFile] = Text("source/" + demoFile);
            for (const std::string &need : Needs(demoFile)) files[need] = Text("source/" + need);
        } else {
            std::string id;
            for (char c : project) id += c == '_' ? '-' : std::tolower(static_cast<unsigned char>(c));
            values["ID"] = id;
            values["FILE"] = "my_demo.cpp";
            values["PROBES"] =
                "    {64, 64, 51, 51, 51, false, \"the middle is inside the triangle, not the "
                "background\"},\n"
                "    {4, 4, 51, 51, 51, true, \"a corner is the dark grey background\"},";
            files["demos/my_demo.cpp"] = Fill(Text("template/my_demo.cpp"), values);
        }
        files["main.cpp"] = Fill(Text("template/demo.main.cpp"), values);
        files["test.cpp"] = Fill(Text("template/demo.test.cpp"), values);
        files["CMakeLists.txt"] = Fill(Text("template/demo.CMakeLists.txt"), values);
        files["README.md"] = Fill(Text("template/demo.README.md"), values);
    }
    files[".gitignore"] = Text("template/gitignore");
    for (const auto &[name, text] : files)
        if (!Write(dir, name, text)) return 1;
    if (!note.empty()) std::fprintf(stderr, "%s new: %s\n", ProgramName().c_str(), note.c_str());
    if (hint.empty())
        std::fprintf(stderr,
                     "%s new: this abinitio is neither installed nor a build tree: configure with "
                     "-DCMAKE_PREFIX_PATH=<abinitio's prefix>\n",
                     ProgramName().c_str());
    std::printf("wrote %s (%zu files); build, run and test it:\n  cd %s\n", dir.string().c_str(),
                files.size(), dir.string().c_str());
    std::istringstream readme(files["README.md"]);
    bool inBlock = false;
    for (std::string line; std::getline(readme, line);) {
        if (line.rfind("```", 0) == 0) {
            if (inBlock) break;
            inBlock = true;
        } else if (inBlock) {
            std::printf("  %s\n", line.c_str());
        }
    }
    return 0;
}

}  // namespace

ABINITIO_COMMAND(new, {"new", "new DIR [--from ID|--book]   start a program of your own in DIR", New});

}  // namespace abinitio::tool
