// Bench.cpp: 'abinitio bench' renders demos headless for a number of frames after a warm-up, with a
// glFinish per frame (so the time is the GPU's, not just the time to queue the commands), and
// reports the median and 95th-percentile frame times on a steady clock. A command of the tool only,
// registered with abinitio::Main as `new` is.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "abinitio/DemoRunner.h"
#include "abinitio/Headless.h"
#include "abinitio/Main.h"
#include "abinitio/RenderTarget.h"
#include "abinitio/ToolCommands.h"
#include "abinitio/ToolOptions.h"

namespace abinitio::tool {

namespace {

const char *help =
    "usage: abinitio bench [ID...] [--size WxH] [--frames N] [--variant V] [--samples N] [--json]\n"
    "  renders each demo ID (default: every demo) headless, in every variant (or only variant V),\n"
    "  for N frames (default 60) after 5 warm-up frames, with glFinish after each, the demo clock\n"
    "  advancing 1/60 s a frame; prints one line per demo and variant: the median and\n"
    "  95th-percentile frame time in milliseconds, frames per second (1 / median) and the renderer.\n"
    "  --size defaults to 512x512, --samples (multisampling) to 4 as for render; --json prints one\n"
    "  JSON object for scripts. Progress goes to stderr. Exit code 1 if any demo fails to run.";

constexpr int kWarmUpFrames = 5;

// One demo and variant to time, and what was measured.
struct Entry {
    const DemoInfo *info = nullptr;
    std::string variant;
    double medianMs = 0, p95Ms = 0, fps = 0;
    std::string renderer, error;
    std::string Name() const { return info->id + (variant.empty() ? "" : ":" + variant); }
};

int UsageError(const std::string &why) {
    const char *name = ProgramName().c_str();
    std::fprintf(stderr, "%s bench: %s (see '%s bench --help')\n", name, why.c_str(), name);
    return 2;
}

// The value at fraction q (0..1) of the sorted samples, by the nearest-rank rule.
double Percentile(const std::vector<double> &sorted, double q) {
    size_t rank = size_t(q * double(sorted.size()) + 0.999999);
    return sorted[std::min(sorted.size() - 1, rank > 0 ? rank - 1 : 0)];
}

// Times one entry's frames into it; false with entry.error if the demo cannot run.
bool TimeEntry(Entry &entry, int width, int height, int frames, int samples) {
    if (!MakeHeadlessContextCurrent(entry.info->profile, &entry.error)) return false;
    while (glGetError() != GL_NO_ERROR) {
    }
    const char *renderer = reinterpret_cast<const char *>(glGetString(GL_RENDERER));
    entry.renderer = renderer ? renderer : "?";
    RenderTarget target;
    if (!target.Create(width, height, samples, &entry.error)) return false;
    SetDefaultFramebuffer(target.DrawFramebuffer());
    std::vector<double> ms;
    {
        DemoRunner runner;
        BindDefaultFramebuffer();
        if (runner.Start(*entry.info, entry.variant, width, height, &entry.error)) {
            double time = 0;
            for (int i = 0; i < kWarmUpFrames + frames; i++, time += 1.0 / 60) {
                auto start = std::chrono::steady_clock::now();
                runner.Display(time);
                glFinish();
                auto end = std::chrono::steady_clock::now();
                if (i >= kWarmUpFrames)
                    ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
            }
        }
    }
    SetDefaultFramebuffer(0);
    if (ms.empty()) return false;
    std::sort(ms.begin(), ms.end());
    entry.medianMs = Percentile(ms, 0.5);
    entry.p95Ms = Percentile(ms, 0.95);
    entry.fps = entry.medianMs > 0 ? 1000 / entry.medianMs : 0;
    return true;
}

// Quotes text as a JSON string.
std::string Json(const std::string &s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += char(c);
        } else if (c < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
            out += buffer;
        } else {
            out += char(c);
        }
    }
    return out + "\"";
}

void PrintText(const std::vector<Entry> &entries, int width, int height, int frames) {
    std::printf("# %dx%d, %d frames after %d warm-up, glFinish per frame\n", width, height, frames,
                kWarmUpFrames);
    std::printf("%-34s %10s %10s %9s  %s\n", "demo", "median ms", "p95 ms", "fps", "renderer");
    for (const Entry &e : entries) {
        if (!e.error.empty())
            std::printf("%-34s failed: %s\n", e.Name().c_str(), e.error.c_str());
        else
            std::printf("%-34s %10.3f %10.3f %9.1f  %s\n", e.Name().c_str(), e.medianMs, e.p95Ms, e.fps,
                        e.renderer.c_str());
    }
}

void PrintJson(const std::vector<Entry> &entries, int width, int height, int frames) {
    std::printf("{\"width\": %d, \"height\": %d, \"frames\": %d, \"warmup\": %d, \"results\": [", width,
                height, frames, kWarmUpFrames);
    for (size_t i = 0; i < entries.size(); i++) {
        const Entry &e = entries[i];
        std::printf("%s\n  {\"id\": %s, \"variant\": %s, ", i ? "," : "", Json(e.info->id).c_str(),
                    Json(e.variant).c_str());
        if (!e.error.empty())
            std::printf("\"error\": %s}", Json(e.error).c_str());
        else
            std::printf("\"median_ms\": %.4f, \"p95_ms\": %.4f, \"fps\": %.2f, \"renderer\": %s}", e.medianMs,
                        e.p95Ms, e.fps, Json(e.renderer).c_str());
    }
    std::printf("\n]}\n");
}

// Times each demo and variant (all when args name none) and prints one line each; returns an exit code.
int Bench(const std::vector<std::string> &args) {
    Options o(args, {"--size", "--frames", "--variant", "--samples"}, {"--json"});
    if (!o.error.empty()) return UsageError(o.error);
    if (o.help) {
        PrintHelp(help);
        return 0;
    }
    int width = 512, height = 512, frames = 60, samples = 4;
    if (o.Has("--size") && !ParseSize(o.Get("--size"), width, height))
        return UsageError("bad size '" + o.Get("--size") + "', expected WxH such as 640x480");
    if (o.Has("--frames")) {
        std::string text = o.Get("--frames");  // kept: end points into it
        char *end = nullptr;
        long n = std::strtol(text.c_str(), &end, 10);
        if (*end != '\0' || n <= 0 || n > 100000)
            return UsageError("--frames needs a count from 1 to 100000");
        frames = int(n);
    }
    if (o.Has("--samples")) samples = std::atoi(o.Get("--samples").c_str());
    std::vector<const DemoInfo *> demos;
    for (const std::string &id : o.positional) {
        const DemoInfo *info = FindDemo(id);
        if (!info) return UsageError("unknown demo '" + id + "'; 'abinitio list' shows the ids");
        demos.push_back(info);
    }
    if (demos.empty())
        for (const DemoInfo &d : Demos()) demos.push_back(&d);
    std::vector<Entry> entries;
    for (const DemoInfo *d : demos) {
        if (o.Has("--variant")) {
            if (!d->HasVariant(o.Get("--variant")))
                return UsageError("demo '" + d->id + "' has no variant '" + o.Get("--variant") + "'");
            entries.push_back({d, o.Get("--variant")});
            continue;
        }
        entries.push_back({d, ""});
        for (const Variant &v : d->variants) entries.push_back({d, v.name});
    }
    int failures = 0;
    for (size_t i = 0; i < entries.size(); i++) {
        Entry &e = entries[i];
        std::fprintf(stderr, "[%zu/%zu] %s\n", i + 1, entries.size(), e.Name().c_str());
        if (!TimeEntry(e, width, height, frames, samples)) {
            if (e.error.empty()) e.error = "no frames were drawn";
            std::fprintf(stderr, "  failed: %s\n", e.error.c_str());
            failures++;
        }
    }
    if (o.Has("--json"))
        PrintJson(entries, width, height, frames);
    else
        PrintText(entries, width, height, frames);
    return failures ? 1 : 0;
}

}  // namespace

ABINITIO_COMMAND(
    bench,
    {"bench", "bench [ID...] [--json]       frame times of demos rendered headless (--size WxH --frames N)",
     Bench});

}  // namespace abinitio::tool
