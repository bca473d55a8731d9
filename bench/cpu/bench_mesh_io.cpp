// Benchmarks of the mesh readers beside their peers in the same run (issue #8): ReadAsciiObj, fast_obj,
// rapidobj and tinyobjloader on a 1000 x 1000 quad grid of v/vt/vn triangles; ReadSTL on a binary
// 1 M-triangle grid beside malloc + fread of the same file; the shared real meshes; and the topology
// passes. The grid files are bench/make_meshes.py's (in build/bench_meshes, or $ABINITIO_BENCH_MESHES);
// without them those benchmarks are skipped with a message saying so. Each peer's counts are checked
// against the grid's. Peak memory (peak_rss_MB) means something only for a process that runs a single
// benchmark: bench/compare_mesh_readers.py runs them so, in fresh processes, alternating.
#include <benchmark/benchmark.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "Ratios.h"
#include "abinitio/MeshFile.h"
#include "abinitio/MeshIO.h"
#include "abinitio/MeshTopology.h"
#include "abinitio/ParseNumber.h"

#ifdef ABINITIO_HAVE_TINYOBJLOADER
#include <tiny_obj_loader.h>
#endif
#ifdef ABINITIO_HAVE_PEERS
#include <fast_obj.h>

#include <rapidobj.hpp>
#endif

using namespace abinitio;
namespace fs = std::filesystem;

namespace {

// What a reader found: the counts every reader must agree on.
struct Counts {
    size_t positions = 0, triangles = 0;
};

// The folder of bench/make_meshes.py's files.
std::string MeshFolder() {
    const char *env = std::getenv("ABINITIO_BENCH_MESHES");
    return env ? env : ABINITIO_BENCH_MESHES;
}

// The grid OBJ (1,002,001 points, 2,000,000 triangles), or "" with the benchmark skipped.
std::string GridObj(benchmark::State &state) {
    std::string file = MeshFolder() + "/grid.obj";
    if (!fs::exists(file))
        state.SkipWithError(("no " + file + ": run bench/make_meshes.py " + MeshFolder()).c_str());
    return fs::exists(file) ? file : "";
}

// The grid STL (1,000,000 triangles), or "" with the benchmark skipped.
std::string GridStl(benchmark::State &state) {
    std::string file = MeshFolder() + "/grid.stl";
    if (!fs::exists(file))
        state.SkipWithError(("no " + file + ": run bench/make_meshes.py " + MeshFolder()).c_str());
    return fs::exists(file) ? file : "";
}

// Reports the file size read per second, the counts, and the process's peak memory so far.
void Report(benchmark::State &state, const std::string &file, const Counts &counts) {
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(fs::file_size(file)));
    state.counters["positions"] = double(counts.positions);
    state.counters["triangles"] = double(counts.triangles);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = double(usage.ru_maxrss) / 1024;
}

// Skips with a message unless a reader's counts are the grid's (a reader that reads less is no peer).
void CheckGridCounts(benchmark::State &state, const Counts &c) {
    if (c.positions != 1002001 || c.triangles != 2000000)
        state.SkipWithError(("counts differ from the grid's 1002001 positions and 2000000 triangles: " +
                             std::to_string(c.positions) + ", " + std::to_string(c.triangles))
                                .c_str());
}

// ReadAsciiObj with normals and uvs: GPU-ready arrays, one vertex per distinct v/vt/vn triplet.
Counts ReadOurs(benchmark::State &state, const std::string &file) {
    MeshData mesh;
    std::string error;
    if (!ReadAsciiObj(file, mesh, &error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(mesh.points.data());
    return {mesh.points.size(), mesh.triangles.size()};
}

#ifdef ABINITIO_HAVE_TINYOBJLOADER
// tinyobjloader's ObjReader with triangulation (its default); no de-duplication.
Counts ReadTiny(benchmark::State &state, const std::string &file) {
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.mtl_search_path = fs::path(file).parent_path().string();
    if (!reader.ParseFromFile(file, config)) state.SkipWithError(reader.Error().c_str());
    size_t corners = 0;
    for (const auto &shape : reader.GetShapes()) corners += shape.mesh.indices.size();
    benchmark::DoNotOptimize(reader.GetAttrib().vertices.data());
    return {reader.GetAttrib().vertices.size() / 3, corners / 3};
}
#endif

#ifdef ABINITIO_HAVE_PEERS
// fast_obj: its arrays as parsed (index triplets per corner, no triangulation or de-duplication).
Counts ReadFastObj(benchmark::State &state, const std::string &file) {
    std::unique_ptr<fastObjMesh, void (*)(fastObjMesh *)> mesh(fast_obj_read(file.c_str()), fast_obj_destroy);
    if (!mesh) {
        state.SkipWithError("fast_obj could not read the file");
        return {};
    }
    size_t triangles = 0;
    for (unsigned f = 0; f < mesh->face_count; f++) triangles += mesh->face_vertices[f] - 2;
    benchmark::DoNotOptimize(mesh->positions);
    return {mesh->position_count - 1, triangles};  // its position 0 is a dummy
}

// rapidobj: ParseFile (it parses on every core it finds), no triangulation or de-duplication.
Counts ReadRapidObj(benchmark::State &state, const std::string &file) {
    rapidobj::Result result = rapidobj::ParseFile(file);
    if (result.error) state.SkipWithError(result.error.code.message().c_str());
    size_t triangles = 0;
    for (const auto &shape : result.shapes)
        for (uint8_t n : shape.mesh.num_face_vertices) triangles += n - 2u;
    benchmark::DoNotOptimize(result.attributes.positions.data());
    return {result.attributes.positions.size() / 3, triangles};
}
#endif

// A grid benchmark: read file with `read` each iteration, check the counts, report.
template <class Read>
void GridObjBenchmark(benchmark::State &state, Read read) {
    std::string file = GridObj(state);
    if (file.empty()) return;
    Counts counts;
    for (auto _ : state) counts = read(state, file);
    CheckGridCounts(state, counts);
    Report(state, file, counts);
}

// Ours on the grid.
void BM_ObjGrid_abinitio(benchmark::State &state) { GridObjBenchmark(state, ReadOurs); }
BENCHMARK(BM_ObjGrid_abinitio)->Unit(benchmark::kMillisecond);

#ifdef ABINITIO_HAVE_PEERS
// fast_obj on the grid.
void BM_ObjGrid_fast_obj(benchmark::State &state) { GridObjBenchmark(state, ReadFastObj); }
BENCHMARK(BM_ObjGrid_fast_obj)->Unit(benchmark::kMillisecond);

// rapidobj on the grid.
void BM_ObjGrid_rapidobj(benchmark::State &state) { GridObjBenchmark(state, ReadRapidObj); }
BENCHMARK(BM_ObjGrid_rapidobj)->Unit(benchmark::kMillisecond);

[[maybe_unused]] const bool objRatios = [] {
    bench::RegisterRatio("BM_ObjGrid_abinitio", "BM_ObjGrid_fast_obj", 1.0);
    bench::RegisterRatio("BM_ObjGrid_abinitio", "BM_ObjGrid_fast_obj", 1.5, "peak_rss_MB");
    bench::RegisterRatio("BM_ObjGrid_abinitio", "BM_ObjGrid_rapidobj", 1.0);
    return true;
}();
#endif

// What parsing on both cores could give (issue #8 asked to measure it): the grid's numbers alone, the
// file already in memory, parsed from line-aligned chunks on 1 or 2 threads, each into its own arrays,
// with the reader's own number parsers. No merge, no de-duplication, no index checks: the part of the
// reader that would split across threads, so its speed-up bounds a chunked reader's from above.
void BM_ObjGridNumbers(benchmark::State &state) {
    std::string file = GridObj(state);
    if (file.empty()) return;
    std::string text;
    {
        std::FILE *f = std::fopen(file.c_str(), "rb");
        text.resize(fs::file_size(file));
        if (!f || std::fread(text.data(), 1, text.size(), f) != text.size())
            state.SkipWithError("cannot read");
        if (f) std::fclose(f);
    }
    text.append(16, '\0');  // the parsers' padding
    const char *begin = text.data(), *end = begin + text.size() - 16;
    int threads = int(state.range(0));
    // line-aligned chunk boundaries
    std::vector<const char *> cuts = {begin};
    for (int t = 1; t < threads; t++) {
        const char *c = begin + (end - begin) * t / threads;
        while (c < end && *c != '\n') c++;
        cuts.push_back(c + 1);
    }
    cuts.push_back(end);
    size_t numbers = 0;
    for (auto _ : state) {
        std::vector<std::vector<float>> floats(static_cast<size_t>(threads));
        std::vector<std::vector<int>> ints(static_cast<size_t>(threads));
        auto parse = [&](int t) {
            std::vector<float> &floatsOut = floats[size_t(t)];
            std::vector<int> &intsOut = ints[size_t(t)];
            size_t bytes = size_t(cuts[size_t(t) + 1] - cuts[size_t(t)]);  // no growing: room for the most
            ReserveLarge(floatsOut, bytes / 9), ReserveLarge(intsOut, bytes / 4);
            for (const char *p = cuts[size_t(t)]; p < cuts[size_t(t) + 1];) {
                bool face = p[0] == 'f';
                bool numbers = p[0] == 'v' || face;
                while (*p != ' ' && *p != '\n') p++;
                while (numbers && *p == ' ') {
                    p++;
                    if (face) {
                        for (int k = 0; k < 3; k++) {
                            int i = 0;
                            p = ParseIntFast(p + (k > 0), i);
                            intsOut.push_back(i);
                        }
                    } else {
                        float f = 0;
                        p = ParseFloatFast(p, f);
                        floatsOut.push_back(f);
                    }
                }
                while (*p != '\n') p++;
                p++;
            }
        };
        std::vector<std::thread> workers;
        for (int t = 1; t < threads; t++) workers.emplace_back(parse, t);
        parse(0);
        for (std::thread &w : workers) w.join();
        numbers = 0;
        for (int t = 0; t < threads; t++) numbers += floats[size_t(t)].size() + ints[size_t(t)].size();
    }
    if (numbers != 1002001 * 8 + 2000000 * 9)
        state.SkipWithError(("not the grid's numbers: " + std::to_string(numbers)).c_str());
    state.counters["numbers"] = double(numbers);
}
BENCHMARK(BM_ObjGridNumbers)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

#ifdef ABINITIO_HAVE_TINYOBJLOADER
// tinyobjloader on the grid.
void BM_ObjGrid_tinyobjloader(benchmark::State &state) { GridObjBenchmark(state, ReadTiny); }
BENCHMARK(BM_ObjGrid_tinyobjloader)->Unit(benchmark::kMillisecond);

// "at least 4x faster than tinyobjloader" is ours / tinyobjloader's <= 0.25
[[maybe_unused]] const bool tinyRatio = [] {
    bench::RegisterRatio("BM_ObjGrid_abinitio", "BM_ObjGrid_tinyobjloader", 0.25);
    return true;
}();
#endif

// An STL benchmark: `read` each iteration, then the bytes per second and the peak memory.
template <class Read>
void GridStlBenchmark(benchmark::State &state, Read read) {
    std::string file = GridStl(state);
    if (file.empty()) return;
    Counts counts;
    for (auto _ : state) counts = read(state, file);
    if (counts.triangles != 1000000)
        state.SkipWithError(
            ("not the grid's 1000000 triangles: " + std::to_string(counts.triangles)).c_str());
    Report(state, file, counts);
}

// The floor: the file's bytes in fresh memory (malloc + fread), with huge pages asked for or not.
Counts ReadStlFloor(benchmark::State &state, const std::string &file, bool hugePages) {
    size_t size = fs::file_size(file);
    std::unique_ptr<char, void (*)(void *)> bytes(static_cast<char *>(std::malloc(size)), std::free);
    if (hugePages) {
        uintptr_t b =
            (reinterpret_cast<uintptr_t>(bytes.get()) + (2u << 20) - 1) & ~uintptr_t((2u << 20) - 1);
        madvise(reinterpret_cast<void *>(b), size - (b - reinterpret_cast<uintptr_t>(bytes.get())),
                MADV_HUGEPAGE);
    }
    std::FILE *f = std::fopen(file.c_str(), "rb");
    if (!f || std::fread(bytes.get(), 1, size, f) != size) state.SkipWithError("cannot read the STL file");
    if (f) std::fclose(f);
    benchmark::DoNotOptimize(bytes.get());
    return {0, (size - 84) / 50};
}

// ReadSTL as triangle triplets with facet normals.
Counts ReadStlOurs(benchmark::State &state, const std::string &file) {
    std::vector<vec3> points, normals;
    std::string error;
    if (!ReadSTL(file, points, normals, &error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(points.data());
    return {points.size(), points.size() / 3};
}

// ReadSTL as an indexed mesh (points welded).
Counts ReadStlWelded(benchmark::State &state, const std::string &file) {
    std::vector<vec3> points;
    std::vector<int3> triangles;
    std::string error;
    if (!ReadSTL(file, points, triangles, &error)) state.SkipWithError(error.c_str());
    benchmark::DoNotOptimize(points.data());
    return {points.size(), triangles.size()};
}

// Ours and the floors on the STL grid.
void BM_StlGrid_abinitio(benchmark::State &state) { GridStlBenchmark(state, ReadStlOurs); }
BENCHMARK(BM_StlGrid_abinitio)->Unit(benchmark::kMillisecond);
void BM_StlGridWelded_abinitio(benchmark::State &state) { GridStlBenchmark(state, ReadStlWelded); }
BENCHMARK(BM_StlGridWelded_abinitio)->Unit(benchmark::kMillisecond);
void BM_StlGrid_malloc_fread(benchmark::State &state) {
    GridStlBenchmark(state,
                     [](benchmark::State &s, const std::string &f) { return ReadStlFloor(s, f, false); });
}
BENCHMARK(BM_StlGrid_malloc_fread)->Unit(benchmark::kMillisecond);
void BM_StlGrid_malloc_fread_hugepages(benchmark::State &state) {
    GridStlBenchmark(state,
                     [](benchmark::State &s, const std::string &f) { return ReadStlFloor(s, f, true); });
}
BENCHMARK(BM_StlGrid_malloc_fread_hugepages)->Unit(benchmark::kMillisecond);

[[maybe_unused]] const bool stlRatios = [] {
    bench::RegisterRatio("BM_StlGrid_abinitio", "BM_StlGrid_malloc_fread", 1.1);
    bench::RegisterRatio("BM_StlGridWelded_abinitio", "BM_StlGrid_malloc_fread", 1.5);
    bench::RegisterRatio("BM_StlGrid_abinitio", "BM_StlGrid_malloc_fread_hugepages", 1.1);
    bench::RegisterRatio("BM_StlGridWelded_abinitio", "BM_StlGrid_malloc_fread_hugepages", 1.5);
    return true;
}();

// A grid of n x n points with its triangles, in memory, for the topology passes.
const MeshData &TopologyGrid() {
    static MeshData grid = [] {
        MeshData g;
        constexpr int n = 709;  // 2 * 708 * 708 = 1,002,528 triangles
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) g.points.push_back(vec3(float(i), float(j), 0));
        for (int j = 0; j + 1 < n; j++)
            for (int i = 0; i + 1 < n; i++) {
                int a = j * n + i;
                g.triangles.push_back(int3(a, a + 1, a + n + 1));
                g.triangles.push_back(int3(a, a + n + 1, a + n));
            }
        return g;
    }();
    return grid;
}

// Triangle adjacency for GL_TRIANGLES_ADJACENCY on a 1M-triangle grid.
void BM_TriangleAdjacencyGrid(benchmark::State &state) {
    const MeshData &grid = TopologyGrid();
    for (auto _ : state) benchmark::DoNotOptimize(TriangleAdjacency(grid.triangles).data());
}
BENCHMARK(BM_TriangleAdjacencyGrid)->Unit(benchmark::kMillisecond);

// Euler characteristic (an edge count) on the grid.
void BM_EulerCharacteristicGrid(benchmark::State &state) {
    const MeshData &grid = TopologyGrid();
    for (auto _ : state)
        benchmark::DoNotOptimize(EulerCharacteristic(int(grid.points.size()), grid.triangles));
}
BENCHMARK(BM_EulerCharacteristicGrid)->Unit(benchmark::kMillisecond);

// The shared real meshes, ours beside the peers, registered only when the files are present.
int RegisterSharedMeshes() {
    std::string dir = std::string(ABINITIO_SOURCE_DIR) + "/../shared/assets/meshes/";
    for (const char *name : {"common-3d-test-models/stanford-bunny.obj", "mori_knob/testObj.obj",
                             "spot/spot_quadrangulated.obj", "spider/spider.obj"}) {
        std::string file = dir + name;
        if (!fs::exists(file)) continue;
        std::string stem = "BM_Obj_" + fs::path(name).stem().string();
        auto add = [&](const std::string &reader, Counts (*read)(benchmark::State &, const std::string &)) {
            benchmark::RegisterBenchmark((stem + "_" + reader).c_str(), [file, read](benchmark::State &s) {
                Counts counts;
                for (auto _ : s) counts = read(s, file);
                Report(s, file, counts);
            })->Unit(benchmark::kMillisecond);
        };
        add("abinitio", ReadOurs);
#ifdef ABINITIO_HAVE_PEERS
        add("fast_obj", ReadFastObj);
        bench::RegisterRatio(stem + "_abinitio", stem + "_fast_obj", 1.0);
#endif
#ifdef ABINITIO_HAVE_TINYOBJLOADER
        add("tinyobjloader", ReadTiny);
#endif
    }
    return 0;
}
[[maybe_unused]] const int registered = RegisterSharedMeshes();

}  // namespace
