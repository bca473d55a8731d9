// Benchmarks of the mesh readers: ReadAsciiObj beside tinyobjloader (when installed) in the same run, on
// a generated ~1M-triangle v/vt/vn grid and on the shared real meshes; ReadSTL on a 1M-triangle binary
// file; and the topology passes on the grid. Generated files go to a temporary folder, removed at exit.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "abinitio/MeshIO.h"
#include "abinitio/MeshTopology.h"

#ifdef ABINITIO_HAVE_TINYOBJLOADER
#include <tiny_obj_loader.h>
#endif

using namespace abinitio;
namespace fs = std::filesystem;

namespace {

constexpr int kGrid = 709;  // 709 x 709 points: 2 * 708 * 708 = 1,002,528 triangles

// The generated files, made once on first use.
struct Generated {
    fs::path dir;
    std::string obj, stl;
    MeshData grid;
    Generated() {
        dir = fs::temp_directory_path() / ("abinitio_bench_mesh_io_" + std::to_string(getpid()));
        fs::create_directories(dir);
        // a gently waved grid with its own normals and uvs, so every corner is a full v/vt/vn triplet
        for (int j = 0; j < kGrid; j++)
            for (int i = 0; i < kGrid; i++) {
                float x = i / float(kGrid - 1), y = j / float(kGrid - 1),
                      z = 0.05f * std::sin(20 * x) * std::cos(17 * y);
                grid.points.push_back(vec3(x, y, z));
                grid.normals.push_back(normalize(
                    vec3(-std::cos(20 * x) * std::cos(17 * y), std::sin(20 * x) * std::sin(17 * y), 1)));
                grid.uvs.push_back(vec2(x, y));
            }
        for (int j = 0; j + 1 < kGrid; j++)
            for (int i = 0; i + 1 < kGrid; i++) {
                int a = j * kGrid + i;
                grid.triangles.push_back(int3(a, a + 1, a + kGrid + 1));
                grid.triangles.push_back(int3(a, a + kGrid + 1, a + kGrid));
            }
        obj = (dir / "grid.obj").string();
        stl = (dir / "grid.stl").string();
        std::string error;
        if (!WriteAsciiObj(obj, grid, &error) || !WriteSTL(stl, grid.points, grid.triangles, true, &error)) {
            std::fprintf(stderr, "bench_mesh_io: %s\n", error.c_str());
            std::exit(1);
        }
    }
    ~Generated() {
        std::error_code ec;
        fs::remove_all(dir, ec);
    }
};

// The generated files (static: removed when the program ends).
const Generated &Files() {
    static Generated generated;
    return generated;
}

// Reports the file size read per second.
void SetBytes(benchmark::State &state, const std::string &file) {
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(fs::file_size(file)));
}

// ReadAsciiObj with normals and uvs (vertices de-duplicated by triplet, as the book's reader does).
void ReadOurs(benchmark::State &state, const std::string &file) {
    size_t triangles = 0;
    for (auto _ : state) {
        MeshData mesh;
        std::string error;
        if (!ReadAsciiObj(file, mesh, &error)) state.SkipWithError(error.c_str());
        triangles = mesh.triangles.size();
        benchmark::DoNotOptimize(mesh.points.data());
    }
    state.counters["triangles"] = double(triangles);
    SetBytes(state, file);
}

#ifdef ABINITIO_HAVE_TINYOBJLOADER
// tinyobjloader's ObjReader with triangulation (its own default); no de-duplication, no .mtl search cost
// beyond what the file asks for.
void ReadTiny(benchmark::State &state, const std::string &file) {
    size_t corners = 0;
    for (auto _ : state) {
        tinyobj::ObjReader reader;
        tinyobj::ObjReaderConfig config;
        config.mtl_search_path = fs::path(file).parent_path().string();
        if (!reader.ParseFromFile(file, config)) state.SkipWithError(reader.Error().c_str());
        corners = 0;
        for (const auto &shape : reader.GetShapes()) corners += shape.mesh.indices.size();
        benchmark::DoNotOptimize(reader.GetAttrib().vertices.data());
    }
    state.counters["triangles"] = double(corners / 3);
    SetBytes(state, file);
}
#endif

// Ours on the generated grid.
void BM_ObjGrid_abinitio(benchmark::State &state) { ReadOurs(state, Files().obj); }
BENCHMARK(BM_ObjGrid_abinitio)->Unit(benchmark::kMillisecond)->MinTime(2);

#ifdef ABINITIO_HAVE_TINYOBJLOADER
// tinyobjloader on the generated grid.
void BM_ObjGrid_tinyobjloader(benchmark::State &state) { ReadTiny(state, Files().obj); }
BENCHMARK(BM_ObjGrid_tinyobjloader)->Unit(benchmark::kMillisecond)->MinTime(2);
#endif

// Binary STL of the same grid: triplets with facet normals.
void BM_StlBinaryGrid_abinitio(benchmark::State &state) {
    for (auto _ : state) {
        std::vector<vec3> points, normals;
        std::string error;
        if (!ReadSTL(Files().stl, points, normals, &error)) state.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(points.data());
    }
    SetBytes(state, Files().stl);
}
BENCHMARK(BM_StlBinaryGrid_abinitio)->Unit(benchmark::kMillisecond);

// Binary STL read as an indexed mesh (points welded).
void BM_StlBinaryGridWelded_abinitio(benchmark::State &state) {
    for (auto _ : state) {
        std::vector<vec3> points;
        std::vector<int3> triangles;
        std::string error;
        if (!ReadSTL(Files().stl, points, triangles, &error)) state.SkipWithError(error.c_str());
        benchmark::DoNotOptimize(points.data());
    }
    SetBytes(state, Files().stl);
}
BENCHMARK(BM_StlBinaryGridWelded_abinitio)->Unit(benchmark::kMillisecond);

// Triangle adjacency for GL_TRIANGLES_ADJACENCY on the 1M-triangle grid.
void BM_TriangleAdjacencyGrid(benchmark::State &state) {
    const MeshData &grid = Files().grid;
    for (auto _ : state) benchmark::DoNotOptimize(TriangleAdjacency(grid.triangles).data());
}
BENCHMARK(BM_TriangleAdjacencyGrid)->Unit(benchmark::kMillisecond);

// Euler characteristic (an edge count) on the grid.
void BM_EulerCharacteristicGrid(benchmark::State &state) {
    const MeshData &grid = Files().grid;
    for (auto _ : state)
        benchmark::DoNotOptimize(EulerCharacteristic(int(grid.points.size()), grid.triangles));
}
BENCHMARK(BM_EulerCharacteristicGrid)->Unit(benchmark::kMillisecond);

// The shared real meshes, ours and tinyobjloader's, registered only when the files are present.
int RegisterSharedMeshes() {
    std::string dir = std::string(ABINITIO_SOURCE_DIR) + "/../shared/assets/meshes/";
    for (const char *name : {"common-3d-test-models/stanford-bunny.obj", "mori_knob/testObj.obj",
                             "spot/spot_quadrangulated.obj", "spider/spider.obj"}) {
        std::string file = dir + name;
        if (!fs::exists(file)) continue;
        std::string stem = fs::path(name).stem().string();
        benchmark::RegisterBenchmark(("BM_Obj_" + stem + "_abinitio").c_str(), [file](benchmark::State &s) {
            ReadOurs(s, file);
        })->Unit(benchmark::kMillisecond);
#ifdef ABINITIO_HAVE_TINYOBJLOADER
        benchmark::RegisterBenchmark(("BM_Obj_" + stem + "_tinyobjloader").c_str(), [file](
                                                                                        benchmark::State &s) {
            ReadTiny(s, file);
        })->Unit(benchmark::kMillisecond);
#endif
    }
    return 0;
}
[[maybe_unused]] const int registered = RegisterSharedMeshes();

}  // namespace
