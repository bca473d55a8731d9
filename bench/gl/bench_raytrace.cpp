// bench_raytrace.cpp: how long the pixel-shader ray tracer of sec. 3.2 takes per frame, headless
// (NOTES.md measured ~14 ms at 512x512 for 3 spheres, 6 planes and 5 bounces on llvmpipe).
// Each iteration is one Display of the demo (the spheres move on 1/60 s) and a glFinish, in wall time,
// since llvmpipe shades on its own threads. Run: build/bench/bench_gl --benchmark_filter=RayTrace
#include <benchmark/benchmark.h>

#include <string>

#include "abinitio/DemoRunner.h"
#include "abinitio/Headless.h"
#include "abinitio/RenderTarget.h"

using namespace abinitio;

namespace {

// Times frames of the raytrace demo's variant at size x size, without multisampling.
void RayTraceFrame(benchmark::State &state, const std::string &variant) {
    int size = int(state.range(0));
    std::string error;
    const DemoInfo *info = FindDemo("raytrace");
    if (!info || !MakeHeadlessContextCurrent(info->profile, &error)) {
        state.SkipWithError(info ? error.c_str() : "no raytrace demo registered");
        return;
    }
    RenderTarget target;
    if (!target.Create(size, size, 0, &error)) {
        state.SkipWithError(error.c_str());
        return;
    }
    SetDefaultFramebuffer(target.DrawFramebuffer());
    {
        DemoRunner runner;
        if (!runner.Start(*info, variant, size, size, &error)) {
            state.SkipWithError(error.c_str());
        } else {
            runner.Display(0);  // the first frame also finishes compiling the shader: keep it out
            glFinish();
            double time = 0;
            for (auto _ : state) {
                runner.Display(time += 1.0 / 60);
                glFinish();
            }
            state.counters["pixels/s"] = benchmark::Counter(double(size) * size * double(state.iterations()),
                                                            benchmark::Counter::kIsRate);
        }
    }
    SetDefaultFramebuffer(0);
}

void RayTrace(benchmark::State &state) { RayTraceFrame(state, ""); }
void RayTraceMirrors(benchmark::State &state) { RayTraceFrame(state, "mirrors"); }
void RayTraceGlass(benchmark::State &state) { RayTraceFrame(state, "glass"); }

}  // namespace

BENCHMARK(RayTrace)->Arg(512)->Arg(256)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RayTraceMirrors)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(RayTraceGlass)->Arg(512)->Unit(benchmark::kMillisecond)->UseRealTime();
