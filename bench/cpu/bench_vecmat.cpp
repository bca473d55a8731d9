// Benchmarks of the mat4 product and inverse, abinitio beside glm in the same run.
// Inputs cycle through a small table of random matrices so nothing folds to a constant.
#include <benchmark/benchmark.h>

#include <glm/glm.hpp>
#include <random>

#include "abinitio/VecMat.h"

using namespace abinitio;

namespace {

constexpr int kTable = 64;  // a power of two, for cheap wrap-around

// The same random matrices in both libraries (transposed into glm's column-major layout).
struct Inputs {
    mat4 ours[kTable];
    glm::mat4 glm[kTable];
    Inputs() {
        std::mt19937 rng(42);
        std::uniform_real_distribution<float> u(-1, 1);
        for (int k = 0; k < kTable; k++)
            for (int r = 0; r < 4; r++)
                for (int c = 0; c < 4; c++) ours[k][r][c] = glm[k][c][r] = u(rng);
    }
};

const Inputs &Table() {
    static Inputs inputs;
    return inputs;
}

// abinitio mat4*mat4.
void BM_Mat4Product_abinitio(benchmark::State &state) {
    const Inputs &in = Table();
    int k = 0;
    for (auto _ : state) {
        mat4 r = in.ours[k] * in.ours[(k + 1) & (kTable - 1)];
        benchmark::DoNotOptimize(r);
        k = (k + 1) & (kTable - 1);
    }
}

// glm mat4*mat4.
void BM_Mat4Product_glm(benchmark::State &state) {
    const Inputs &in = Table();
    int k = 0;
    for (auto _ : state) {
        glm::mat4 r = in.glm[k] * in.glm[(k + 1) & (kTable - 1)];
        benchmark::DoNotOptimize(r);
        k = (k + 1) & (kTable - 1);
    }
}

// abinitio Inverse(mat4) (includes the singularity check and identity fallback).
void BM_Mat4Inverse_abinitio(benchmark::State &state) {
    const Inputs &in = Table();
    int k = 0;
    for (auto _ : state) {
        mat4 r = Inverse(in.ours[k]);
        benchmark::DoNotOptimize(r);
        k = (k + 1) & (kTable - 1);
    }
}

// glm::inverse(mat4) (no singularity check).
void BM_Mat4Inverse_glm(benchmark::State &state) {
    const Inputs &in = Table();
    int k = 0;
    for (auto _ : state) {
        glm::mat4 r = glm::inverse(in.glm[k]);
        benchmark::DoNotOptimize(r);
        k = (k + 1) & (kTable - 1);
    }
}

// abinitio mat4*vec4.
void BM_Mat4TimesVec4_abinitio(benchmark::State &state) {
    const Inputs &in = Table();
    vec4 v(1, 2, 3, 1);
    int k = 0;
    for (auto _ : state) {
        vec4 r = in.ours[k] * v;
        benchmark::DoNotOptimize(r);
        k = (k + 1) & (kTable - 1);
    }
}

// glm mat4*vec4.
void BM_Mat4TimesVec4_glm(benchmark::State &state) {
    const Inputs &in = Table();
    glm::vec4 v(1, 2, 3, 1);
    int k = 0;
    for (auto _ : state) {
        glm::vec4 r = in.glm[k] * v;
        benchmark::DoNotOptimize(r);
        k = (k + 1) & (kTable - 1);
    }
}

}  // namespace

BENCHMARK(BM_Mat4Product_abinitio);
BENCHMARK(BM_Mat4Product_glm);
BENCHMARK(BM_Mat4Inverse_abinitio);
BENCHMARK(BM_Mat4Inverse_glm);
BENCHMARK(BM_Mat4TimesVec4_abinitio);
BENCHMARK(BM_Mat4TimesVec4_glm);
