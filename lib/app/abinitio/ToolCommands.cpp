#include "abinitio/ToolCommands.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "abinitio/Assets.h"
#include "abinitio/ContactSheet.h"
#include "abinitio/Headless.h"
#include "abinitio/HugePages.h"
#include "abinitio/Main.h"
#include "abinitio/ToolOptions.h"
#include "abinitio/Window.h"

namespace abinitio::tool {

namespace {

// Prints a usage error and returns exit code 2.
int UsageError(const std::string &command, const std::string &why) {
    const char *name = ProgramName().c_str();
    std::fprintf(stderr, "%s %s: %s (see '%s %s --help')\n", name, command.c_str(), why.c_str(), name,
                 command.c_str());
    return 2;
}

// Checks a demo id and variant, printing the reason when they are wrong.
bool ValidDemo(const std::string &command, const std::string &id, const std::string &variant) {
    const DemoInfo *info = FindDemo(id);
    if (!info) {
        UsageError(command, "unknown demo '" + id + "'; 'abinitio list' shows the ids");
        return false;
    }
    if (!info->HasVariant(variant)) {
        std::string names;
        for (const Variant &v : info->variants) names += " " + v.name;
        UsageError(command, "demo '" + id + "' has no variant '" + variant + "'" +
                                (names.empty() ? "; it has none" : "; its variants are:" + names));
        return false;
    }
    return true;
}

bool ParseTime(const std::string &text, double &time) {
    char *end = nullptr;
    time = std::strtod(text.c_str(), &end);
    return !text.empty() && *end == '\0' && time >= 0 && time < 1e7;
}

// Escapes text for HTML.
std::string Html(const std::string &s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

}  // namespace

bool ParseSamples(const std::string &text, int &samples) {
    char *end = nullptr;
    long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || n < 0 || n > 64) return false;
    samples = int(n);
    return true;
}

bool ParseSize(const std::string &text, int &width, int &height) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
        return false;
    if (w <= 0 || h <= 0 || w > kMaxSizeSide || h > kMaxSizeSide) return false;
    width = w, height = h;
    return true;
}

std::string SizeError(const std::string &text) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    bool wellFormed =
        std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) == 3 && (x == 'x' || x == 'X');
    if (wellFormed && w > 0 && h > 0)
        return "bad size '" + text + "': each side may be at most " + std::to_string(kMaxSizeSide) +
               " pixels";
    return "bad size '" + text + "', expected WxH such as 640x480 (each side 1 to " +
           std::to_string(kMaxSizeSide) + ")";
}

int List(const Args &args) {
    Options o(args, {}, {"--ids"});
    if (!o.error.empty()) return UsageError("list", o.error);
    if (o.help) {
        PrintHelp(
            "usage: abinitio list [--ids]\n  the demos in book order: id, chapter, section, title and "
            "variants;\n"
            "  --ids prints only 'id' and 'id:variant' lines (for scripts)");
        return 0;
    }
    for (const DemoInfo &d : Demos()) {
        if (o.Has("--ids")) {
            std::printf("%s\n", d.id.c_str());
            for (const Variant &v : d.variants) std::printf("%s:%s\n", d.id.c_str(), v.name.c_str());
            continue;
        }
        std::printf("%-20s ch%-3d %-6s %s\n", d.id.c_str(), d.chapter, d.section.c_str(), d.title.c_str());
        for (const Variant &v : d.variants)
            std::printf("%-20s %-12s --variant %s: %s\n", "", "", v.name.c_str(), v.description.c_str());
    }
    return 0;
}

int Run(const Args &args) {
    Options o(args, {"--variant", "--size", "--frames", "--seconds", "--time", "--screenshot", "--events"});
    if (!o.error.empty()) return UsageError("run", o.error);
    if (o.help) {
        PrintHelp(
            "usage: abinitio run [ID] [--variant V] [--size WxH] [--frames N --screenshot FILE.png]\n"
            "                        [--time T] [--events SCRIPT]\n"
            "  opens a window on demo ID (default: the first). In the window: PageUp/PageDown or arrows\n"
            "  step through the demos, Tab through variants, F12 saves a screenshot, H shows help, Esc "
            "quits.\n"
            "  --frames N stops after N frames, --screenshot saves the last one, --time pins the clock,\n"
            "  --events plays a script (as for render; app keys such as PageDown work too), one event a "
            "frame.\n"
            "  --seconds T stops after T seconds of the interactive loop (--screenshot saves the last "
            "frame)\n"
            "  and prints 'frames: N in T s'.");
        return 0;
    }
    WindowOptions w;
    if (!o.positional.empty()) w.id = o.positional[0];
    w.variant = o.Get("--variant");
    if (!w.id.empty() && !ValidDemo("run", w.id, w.variant)) return 2;
    if (o.Has("--size") && !ParseSize(o.Get("--size"), w.width, w.height))
        return UsageError("run", SizeError(o.Get("--size")));
    if (o.Has("--frames")) w.frames = std::atoi(o.Get("--frames").c_str());
    if (o.Has("--frames") && w.frames <= 0) return UsageError("run", "--frames needs a positive count");
    if (o.Has("--time") && !ParseTime(o.Get("--time"), w.fixedTime))
        return UsageError("run", "bad time '" + o.Get("--time") + "'");
    if (o.Has("--seconds") && !(ParseTime(o.Get("--seconds"), w.seconds) && w.seconds > 0))
        return UsageError("run", "bad --seconds '" + o.Get("--seconds") + "', expected seconds > 0");
    w.screenshot = o.Get("--screenshot");
    std::string error;
    if (o.Has("--events") && !LoadEvents(o.Get("--events"), w.events, &error))
        return UsageError("run", error);
    if (!DisplayAvailable()) {
        std::fprintf(
            stderr,
            "abinitio run: no display (DISPLAY is not set); use 'abinitio render' or 'abinitio gallery'\n");
        return 1;
    }
    return RunWindow(w);
}

int Render(const Args &args) {
    Options o(args, {"--variant", "--size", "--time", "--out", "--events", "--samples"});
    if (!o.error.empty()) return UsageError("render", o.error);
    if (o.help) {
        PrintHelp(
            "usage: abinitio render ID --out FILE.png [--size WxH] [--time T] [--variant V] [--events "
            "SCRIPT]\n"
            "  renders demo ID headless at time T seconds (default 0) and size WxH (default 512x512,\n"
            "  at most 8192 a side).\n"
            "  SCRIPT is a file, or inline text with ';' between events, one event each:\n"
            "    TIME down X Y [left|right|middle] [shift] [ctrl] [alt]   TIME move X Y   TIME up X Y\n"
            "    TIME wheel SPIN [shift]   TIME key NAME [shift]      (X, Y: pixels from the lower left)\n"
            "  e.g. --events '0.5 down 100 100; 0.6 move 200 100; 0.7 up 200 100; 1 key Tab'\n"
            "  --samples N sets multisampling (default 4, clamped to the GL's maximum; 0 for none).");
        return 0;
    }
    if (o.positional.size() != 1) return UsageError("render", "needs exactly one demo ID");
    RenderRequest r;
    r.id = o.positional[0];
    r.variant = o.Get("--variant");
    if (!ValidDemo("render", r.id, r.variant)) return 2;
    if (!o.Has("--out")) return UsageError("render", "needs --out FILE.png");
    if (o.Has("--size") && !ParseSize(o.Get("--size"), r.width, r.height))
        return UsageError("render", SizeError(o.Get("--size")));
    if (o.Has("--time") && !ParseTime(o.Get("--time"), r.time))
        return UsageError("render", "bad time '" + o.Get("--time") + "', expected seconds >= 0");
    if (o.Has("--samples") && !ParseSamples(o.Get("--samples"), r.samples))
        return UsageError("render",
                          "bad --samples '" + o.Get("--samples") + "', expected a count from 0 to 64");
    std::string error;
    if (o.Has("--events") && !LoadEvents(o.Get("--events"), r.events, &error))
        return UsageError("render", error);
    RenderResult result;
    if (!RenderDemo(r, result, &error)) {
        std::fprintf(stderr, "abinitio render: %s: %s\n", r.id.c_str(), error.c_str());
        return 1;
    }
    if (!WritePNG(o.Get("--out"), result.image, &error)) {
        std::fprintf(stderr, "abinitio render: %s\n", error.c_str());
        return 1;
    }
    if (result.glErrors)
        std::fprintf(stderr, "abinitio render: %d GL errors while rendering\n", result.glErrors);
    return result.glErrors ? 1 : 0;
}

// `gallery --sheet FILE.png`: every demo's default picture, labelled with its id, in one PNG grid.
static int Sheet(const Options &o) {
    std::string path = o.Get("--sheet");
    SheetLayout layout;
    if (o.Has("--size") && !ParseSize(o.Get("--size"), layout.cellWidth, layout.cellHeight))
        return UsageError("gallery", SizeError(o.Get("--size")));
    if (o.Has("--time") && !ParseTime(o.Get("--time"), layout.time)) return UsageError("gallery", "bad time");
    if (o.Has("--columns") && (layout.columns = std::atoi(o.Get("--columns").c_str())) <= 0)
        return UsageError("gallery", "bad --columns '" + o.Get("--columns") + "', expected a count > 0");
    // The folder is checked first, so that a wrong path fails in a moment rather than after every demo.
    std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
    if (!std::filesystem::is_directory(folder) || access(folder.c_str(), W_OK) != 0) {
        std::fprintf(stderr, "abinitio gallery: cannot write %s: %s is not a writable folder\n", path.c_str(),
                     folder.c_str());
        return 1;
    }
    std::vector<const DemoInfo *> demos;
    for (const DemoInfo &d : Demos()) demos.push_back(&d);
    Image sheet;
    std::vector<std::string> failed;
    std::string error;
    if (!RenderContactSheet(demos, layout, sheet, &failed, &error) || !WritePNG(path, sheet, &error)) {
        std::fprintf(stderr, "abinitio gallery: %s\n", error.c_str());
        return 1;
    }
    for (const std::string &f : failed)
        std::fprintf(stderr, "abinitio gallery: not rendered: %s\n", f.c_str());
    std::printf("%s\n", path.c_str());
    return failed.empty() ? 0 : 1;
}

int Gallery(const Args &args) {
    Options o(args, {"--out", "--size", "--time", "--sheet", "--columns"});
    if (!o.error.empty()) return UsageError("gallery", o.error);
    if (o.help) {
        PrintHelp(
            "usage: abinitio gallery [--out DIR] [--size WxH] [--time T]\n"
            "       abinitio gallery --sheet FILE.png [--size WxH] [--columns N] [--time T]\n"
            "  renders every demo and variant headless (default 256x256 at T = 1 s) into DIR\n"
            "  (default ./gallery) and writes DIR/index.html; prints the page's path.\n"
            "  --sheet: every demo's default picture (default 160x160 each), its id written under it,\n"
            "  N to a row (default 8), in one PNG.");
        return 0;
    }
    if (o.Has("--sheet"))
        return o.Has("--out") ? UsageError("gallery", "--sheet and --out exclude each other") : Sheet(o);
    if (o.Has("--columns")) return UsageError("gallery", "--columns goes with --sheet");
    std::string dir = o.Get("--out", "gallery");
    int w = 256, h = 256;
    double time = 1;
    if (o.Has("--size") && !ParseSize(o.Get("--size"), w, h))
        return UsageError("gallery", SizeError(o.Get("--size")));
    if (o.Has("--time") && !ParseTime(o.Get("--time"), time)) return UsageError("gallery", "bad time");
    if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
        std::fprintf(stderr, "abinitio gallery: cannot create %s: %s\n", dir.c_str(), std::strerror(errno));
        return 1;
    }
    // The page is written once before any demo is rendered, so that an --out naming a file or an
    // unwritable place fails in a moment rather than after every demo.
    std::string page = dir + "/index.html";
    struct stat st;
    if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        std::fprintf(stderr, "abinitio gallery: --out %s is not a folder\n", dir.c_str());
        return 1;
    }
    std::ofstream probe(page);
    probe << "<!doctype html>\n<title>abinitio gallery (rendering)</title>\n";
    if (!probe.flush()) {
        std::fprintf(stderr, "abinitio gallery: cannot write %s: %s\n", page.c_str(), std::strerror(errno));
        return 1;
    }
    struct Entry {
        const DemoInfo *info;
        std::string variant;
    };
    std::vector<Entry> entries;
    for (const DemoInfo &d : Demos()) {
        entries.push_back({&d, ""});
        for (const Variant &v : d.variants) entries.push_back({&d, v.name});
    }
    std::string html =
        "<!doctype html>\n<meta charset=\"utf-8\">\n<title>abinitio gallery</title>\n"
        "<style>body{font-family:sans-serif;background:#222;color:#ddd}figure{display:inline-block;margin:"
        "8px;"
        "width:" +
        std::to_string(w) +
        "px;vertical-align:top}img{border:1px solid #555}figcaption{font-size:13px}"
        "small{color:#999}</style>\n<h1>abinitio — the demos of <i>Computer Graphics: Implementation and "
        "Explanation</i></h1>\n";
    int failures = 0, index = 0;
    for (const Entry &e : entries) {
        std::string name = e.info->id + (e.variant.empty() ? "" : "-" + e.variant);
        std::fprintf(stderr, "[%d/%zu] %s\n", ++index, entries.size(), name.c_str());
        RenderRequest r;
        r.id = e.info->id, r.variant = e.variant, r.width = w, r.height = h, r.time = time;
        RenderResult result;
        std::string error;
        bool ok = RenderDemo(r, result, &error) && WritePNG(dir + "/" + name + ".png", result.image, &error);
        if (!ok) {
            failures++;
            std::fprintf(stderr, "  failed: %s\n", error.c_str());
        }
        html += "<figure>" +
                (ok ? "<img src=\"" + Html(name) + ".png\" width=" + std::to_string(w) + ">"
                    : "<p>not rendered: " + Html(error) + "</p>") +
                "<figcaption><b>" + Html(e.info->id) + (e.variant.empty() ? "" : " : " + Html(e.variant)) +
                "</b><br>" + Html(e.info->title) + "<br><small>chapter " + std::to_string(e.info->chapter) +
                ", section " + Html(e.info->section) + "</small></figcaption></figure>\n";
    }
    std::ofstream out(page);
    out << html;
    if (!out) {
        std::fprintf(stderr, "abinitio gallery: cannot write %s\n", page.c_str());
        return 1;
    }
    std::printf("%s\n", page.c_str());
    return failures ? 1 : 0;
}

int Info(const Args &args) {
    Options o(args, {}, {"--compat"});
    if (!o.error.empty()) return UsageError("info", o.error);
    if (o.help) {
        PrintHelp(
            "usage: abinitio info [--compat]\n  vendor, renderer, GL and GLSL versions, profile and limits "
            "of the\n"
            "  headless OpenGL context (core profile; --compat for the compatibility profile)");
        return 0;
    }
    std::string error;
    if (!MakeHeadlessContextCurrent(o.Has("--compat") ? Profile::Compatibility : Profile::Core, &error)) {
        std::fprintf(stderr, "abinitio info: %s\n", error.c_str());
        return 1;
    }
    std::fputs(GLInfoText().c_str(), stdout);
    // Where the run-time files come from: the install's share/abinitio, or the source tree's assets.
    std::string font = FindAsset("fonts/Hack-Regular.ttf");
    std::printf("assets: %s\n", font.empty()
                                    ? "not found (set ABINITIO_ASSET_DIR)"
                                    : std::filesystem::path(font).parent_path().parent_path().c_str());
    std::printf("huge-page malloc: %s\n", HugePageMallocStatus().c_str());
    return 0;
}

}  // namespace abinitio::tool
