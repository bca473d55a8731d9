// The abinitio command line: exit codes and messages for good and bad use.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "Harness.h"
#include "abinitio/HugePages.h"

namespace abinitio::test {
namespace {

struct Result {
    int code;
    std::string output;  // stdout and stderr together
};

// Runs the tool with arguments through the shell, with optional environment assignments first;
// stderr goes with stdout unless withStderr is false (then it is discarded).
Result Tool(const std::string &args, const std::string &environment = "", bool withStderr = true) {
    std::string command =
        environment + std::string(ABINITIO_TOOL) + " " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
    Result r{-1, ""};
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    for (size_t n; (n = fread(buffer, 1, sizeof(buffer), pipe)) > 0;) r.output.append(buffer, n);
    int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

TEST(Tool, ListsDemosInBookOrder) {
    Result r = Tool("list");
    EXPECT_EQ(r.code, 0);
    size_t clear = r.output.find("clear"), chess = r.output.find("chessboard");
    ASSERT_NE(clear, std::string::npos) << r.output;
    ASSERT_NE(chess, std::string::npos) << r.output;
    EXPECT_LT(clear, chess);
    EXPECT_NE(r.output.find("--variant checker"), std::string::npos);
}

// `list` shows what the registration says: every demo's title and every variant with its description.
TEST(Tool, ListComesFromTheRegistration) {
    Result r = Tool("list");
    ASSERT_EQ(r.code, 0) << r.output;
    for (const DemoInfo &d : Demos()) {
        EXPECT_NE(r.output.find(d.id), std::string::npos) << d.id;
        EXPECT_NE(r.output.find(d.title), std::string::npos) << d.id;
        for (const Variant &v : d.variants)
            EXPECT_NE(r.output.find("--variant " + v.name + ": " + v.description), std::string::npos)
                << d.id << ":" << v.name;
    }
}

TEST(Tool, HelpEverywhere) {
    for (const char *command : {"--help", "list --help", "run --help", "render --help", "gallery --help",
                                "info --help", "bench --help"}) {
        Result r = Tool(command);
        EXPECT_EQ(r.code, 0) << command;
        EXPECT_NE(r.output.find("usage"), std::string::npos) << command << ": " << r.output;
    }
}

TEST(Tool, BadUseExitsTwoWithAReason) {
    struct Case {
        const char *args, *says;
    } cases[] = {{"frobnicate", "unknown command"},
                 {"render nosuch --out x.png", "unknown demo 'nosuch'"},
                 {"render chessboard --variant nope --out x.png", "no variant 'nope'"},
                 {"render chessboard --size 0x5 --out x.png", "bad size"},
                 {"render chessboard --size abc --out x.png", "bad size"},
                 {"render chessboard --time -1 --out x.png", "bad time"},
                 {"render chessboard", "--out"},
                 {"render chessboard --out x.png --events '1 jump'", "jump"},
                 {"render chessboard --bogus --out x.png", "unknown option --bogus"},
                 {"run nosuch", "unknown demo"},
                 {"run chessboard --seconds 0", "bad --seconds"},
                 {"bench nosuch", "unknown demo 'nosuch'"},
                 {"bench chessboard --variant nope", "no variant 'nope'"},
                 {"bench chessboard --frames 0", "--frames"},
                 {"bench chessboard --size 3", "bad size"}};
    for (const Case &c : cases) {
        Result r = Tool(c.args);
        EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    }
    EXPECT_EQ(Tool("").code, 2);
}

// Options that used to be accepted and then failed late, took gigabytes, or meant something else.
TEST(Tool, ImpossibleOptionsAreRefusedUpFront) {
    std::string folder = OutputDir();
    struct Case {
        std::string args, says;
    } cases[] = {{"render chessboard --size 16384x16384 --out x.png", "at most 8192"},
                 {"render chessboard --size 8193x10 --out x.png", "at most 8192"},
                 {"view any.obj --size 10x9000 --out x.png", "at most 8192"},
                 {"render chessboard --samples abc --out x.png", "bad --samples 'abc'"},
                 {"render chessboard --samples 4x --out x.png", "bad --samples '4x'"},
                 {"render chessboard --samples -1 --out x.png", "bad --samples '-1'"},
                 {"render chessboard --events " + folder + " --out x.png", "is a folder"},
                 {"render chessboard --events /dev/zero --out x.png", "not a regular file"}};
    for (const Case &c : cases) {
        Result r = Tool(c.args);
        EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    }
}

// A FIFO given as events, mesh or texture file is refused at once; `timeout` ends a tool that blocks.
TEST(Tool, FifoArgumentsAreRefusedWithoutBlocking) {
    std::string fifo = OutputDir() + "/tool-fifo.obj", out = OutputDir() + "/never.png",
                mesh = std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/spot_triangulated.obj";
    std::remove(fifo.c_str());
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    struct Case {
        std::string args;
        int code;
    } cases[] = {{"render chessboard --size 8x8 --events " + fifo + " --out " + out, 2},
                 {"view " + fifo + " --size 8x8 --out " + out, 1},
                 {"view " + mesh + " --texture " + fifo + " --size 8x8 --out " + out, 1}};
    for (const Case &c : cases) {
        Result r = Tool(c.args, "timeout 20 ");
        EXPECT_EQ(r.code, c.code) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(fifo + ": is a FIFO"), std::string::npos) << c.args << ": " << r.output;
    }
    std::remove(fifo.c_str());
}

// A gallery --out that names a file fails before rendering a single demo.
TEST(Tool, GalleryIntoAFileFailsBeforeRendering) {
    std::string file = OutputDir() + "/gallery-is-a-file";
    { std::ofstream(file) << "x"; }
    Result r = Tool("gallery --size 8x8 --out " + file);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find(file + " is not a folder"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("[1/"), std::string::npos) << "rendered before checking: " << r.output;
}

TEST(Tool, UnwritableOutputExitsOneNamingThePath) {
    Result r = Tool("render clear --size 16x16 --out /nonexistent-dir/x.png");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find("/nonexistent-dir/x.png"), std::string::npos) << r.output;
}

TEST(Tool, RenderWritesThePictureItWasAskedFor) {
    std::string out = OutputDir() + "/tool-render.png";
    std::remove(out.c_str());
    Result r = Tool("render chessboard --size 64x32 --time 1 --events '0.5 key Tab' --out " + out);
    ASSERT_EQ(r.code, 0) << r.output;
    Image image, expected = Render("chessboard", "checker", 64, 32, 1);
    std::string error;
    ASSERT_TRUE(ReadImage(out, image, &error)) << error;
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 32);
    EXPECT_EQ(MeanDifference(image, expected), 0) << "Tab should have selected the first variant, checker";
}

// With no EGL vendor (glvnd told to load none) the tool says so and exits 1, never crashes.
TEST(Tool, NoUsableOpenGLIsAClearError) {
    for (const char *args : {"info", "render clear --size 8x8 --out /tmp/abinitio-never.png"}) {
        Result r = Tool(args, "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json ");
        EXPECT_EQ(r.code, 1) << args << ": " << r.output;
        EXPECT_NE(r.output.find("no usable OpenGL"), std::string::npos) << args << ": " << r.output;
    }
}

// How far the middle of `abinitio view mesh --size 96x96` is from its corner (the background), or -1
// with a test failure if the view fails.
int ViewMiddleAgainstCorner(const std::string &mesh, const std::string &out) {
    std::remove(out.c_str());
    Result r = Tool("view " + mesh + " --size 96x96 --out " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    Image image;
    std::string error;
    if (r.code != 0) return -1;
    if (!ReadImage(out, image, &error)) {
        ADD_FAILURE() << error;
        return -1;
    }
    return Distance(Pixel(image, 48, 40), Pixel(image, 1, 1));
}

TEST(Tool, ViewRendersAMeshFile) {
    // The grey mesh covers the middle; the corner is the background.
    std::string mesh = std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/spot_triangulated.obj";
    EXPECT_GT(ViewMiddleAgainstCorner(mesh, OutputDir() + "/tool-view.png"), 60)
        << "no mesh in the middle of the picture";
}

// Coordinates near the float limit (3.4e38), whose range overflows a float, are still scaled to the
// view (SetUnitSize in double): the triangle fills the middle rather than leaving the picture blank.
TEST(Tool, ViewOfCoordinatesNearTheFloatLimitIsNotBlank) {
    std::string mesh = OutputDir() + "/far.obj";
    { std::ofstream(mesh) << "v -3e38 -3e38 0\nv 3e38 -3e38 0\nv 0 3e38 1e38\nf 1 2 3\n"; }
    EXPECT_GT(ViewMiddleAgainstCorner(mesh, OutputDir() + "/tool-view-far.png"), 60)
        << "no triangle in the middle of the picture";
}

// A mesh without uvs cannot show a texture: view still renders it, and says why it is plain.
TEST(Tool, ViewWarnsWhenTheMeshHasNoUvsForTheTexture) {
    std::string stl = OutputDir() + "/no-uvs.stl", out = OutputDir() + "/tool-view-stl.png",
                texture = std::string(ABINITIO_SOURCE_DIR) + "/assets/meshes/spot/spot_texture.png";
    {
        std::ofstream(stl) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                              "vertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
    }
    Result r = Tool("view " + stl + " --texture " + texture + " --size 32x32 --out " + out);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("warning: " + stl + " has no texture coordinates"), std::string::npos)
        << r.output;
}

// True in a build with AddressSanitizer, whose shadow memory no address-space limit leaves room for.
constexpr bool kAddressSanitizer =
#if defined(__SANITIZE_ADDRESS__)
    true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    true;
#else
    false;
#endif
#else
    false;
#endif

// A GL out of memory is one line saying what could not be allocated, not the GL's messages for each
// failed call and the incomplete framebuffer after. Each address-space limit makes llvmpipe run out
// at another allocation of the render target (the colour texture, the multisampled buffers: 2.3 GB
// in all, more than any limit here). Above them llvmpipe itself may crash (in glLinkProgram, out of
// memory for its compiler), which no message of ours can mend.
TEST(Tool, OutOfMemoryIsOneLineSayingWhatCouldNotBeAllocated) {
    if (kAddressSanitizer) GTEST_SKIP() << "an address-space limit leaves AddressSanitizer no room";
    std::string out = OutputDir() + "/never-out-of-memory.png";
    int ranOut = 0;
    for (int megabytes : {700, 1100, 2000}) {
        Result r = Tool("render triangle --size 8192x8192 --samples 4 --out " + out,
                        "ulimit -v " + std::to_string(megabytes * 1024) + "; ");
        if (r.code == 0) continue;  // this GL fitted within the limit
        ranOut++;
        EXPECT_EQ(r.code, 1) << megabytes << " MB: " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << megabytes << " MB: " << r.output;
        EXPECT_NE(r.output.find("out of memory for the 8192x8192 "), std::string::npos)
            << megabytes << " MB: " << r.output;
    }
    EXPECT_GT(ranOut, 0) << "no limit made the render run out of memory, so nothing was checked";
}

TEST(Tool, ViewNamesABadOrMissingMeshFile) {
    std::string garbage = OutputDir() + "/garbage.obj";
    { std::ofstream(garbage) << "this is not an obj file\n"; }
    for (const std::string &file : {std::string("/nonexistent/mesh.obj"), garbage}) {
        Result r = Tool("view " + file + " --out " + OutputDir() + "/never.png");
        EXPECT_EQ(r.code, 1) << r.output;
        EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    }
    EXPECT_EQ(Tool("view").code, 2);
    EXPECT_EQ(Tool("view --help").code, 0);
}

TEST(Tool, InfoNamesTheRenderer) {
    Result r = Tool("info");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.output.find("renderer:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("GLSL version:"), std::string::npos) << r.output;
}

// The tool starts itself again once with huge pages for malloc where they help (HugePages.h), with its
// arguments intact, and not when GLIBC_TUNABLES already says what to do about them.
TEST(Tool, RestartsWithHugePageMallocWhereItHelps) {
    // whether this machine and build would restart, asked as the tool will be: without GLIBC_TUNABLES
    std::string why;
    {
        const char *set = std::getenv("GLIBC_TUNABLES");
        std::string saved = set ? set : "";
        unsetenv("GLIBC_TUNABLES");
        why = HugePageMallocWhyNot();
        if (set) setenv("GLIBC_TUNABLES", saved.c_str(), 1);
    }
    std::string clean = "env -u GLIBC_TUNABLES -u ABINITIO_HUGEPAGE_RESTART ";
    Result r = Tool("info", clean);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(why.empty() ? "huge-page malloc: on (GLIBC_TUNABLES=glibc.malloc.hugetlb=1)"
                                        : "huge-page malloc: off (" + why + ")"),
              std::string::npos)
        << r.output;
    // the caller's tunables are kept, and an explicit choice is left alone
    r = Tool("info", clean + "GLIBC_TUNABLES=glibc.malloc.check=0 ");
    ASSERT_EQ(r.code, 0) << r.output;
    if (why.empty()) {
        EXPECT_NE(r.output.find("on (GLIBC_TUNABLES=glibc.malloc.check=0:glibc.malloc.hugetlb=1)"),
                  std::string::npos)
            << r.output;
    }
    r = Tool("info", clean + "GLIBC_TUNABLES=glibc.malloc.hugetlb=0 ");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("huge-page malloc: off ("), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("huge-page malloc: on"), std::string::npos) << r.output;
    // arguments with spaces survive the restart
    std::string dir = OutputDir() + "/a folder with spaces";
    std::filesystem::create_directories(dir);
    std::filesystem::remove(dir + "/the triangle.png");
    r = Tool("render triangle --size 16x16 --out '" + dir + "/the triangle.png'", clean);
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(std::filesystem::exists(dir + "/the triangle.png")) << r.output;
}

TEST(Tool, GalleryWritesAPageWithEveryDemo) {
    std::string dir = OutputDir() + "/gallery";
    Result r = Tool("gallery --size 32x32 --out " + dir);
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream page(dir + "/index.html");
    ASSERT_TRUE(page) << r.output;
    std::string html((std::istreambuf_iterator<char>(page)), std::istreambuf_iterator<char>());
    for (const DemoInfo &d : Demos()) {
        EXPECT_NE(html.find(d.id + ".png"), std::string::npos) << d.id;
        for (const Variant &v : d.variants)
            EXPECT_NE(html.find(d.id + "-" + v.name + ".png"), std::string::npos);
    }
    EXPECT_NE(r.output.find("[1/"), std::string::npos) << "no progress shown";
}

// A new, empty folder for `abinitio new` to write into (removed with its contents by the next run).
std::string FreshFolder(const std::string &name) {
    std::string dir = OutputDir() + "/new-" + name;
    std::filesystem::remove_all(dir);
    return dir;
}

// The text of a file, or "" if it cannot be read.
std::string Slurp(const std::string &path) {
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(ToolNew, BadUseExitsTwoWithAReason) {
    struct Case {
        const char *args, *says;
    } cases[] = {{"new", "exactly one folder"},
                 {"new /tmp/abinitio-new-never --from nosuch", "unknown demo 'nosuch'"},
                 {"new /tmp/abinitio-new-never --from triangle --book", "exclude each other"},
                 {"new /tmp/abinitio-new-never --frobnicate", "unknown option"}};
    for (const Case &c : cases) {
        Result r = Tool(c.args);
        EXPECT_EQ(r.code, 2) << c.args << ": " << r.output;
        EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    }
    EXPECT_FALSE(std::filesystem::exists("/tmp/abinitio-new-never"));
}

TEST(ToolNew, FromADemoShipsItsSourceHelpersAndShaders) {
    std::string cube = FreshFolder("cube"), ray = FreshFolder("ray");
    Result r = Tool("new " + cube + " --from textured-cube");
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("ctest --test-dir build"), std::string::npos)
        << "no commands shown: " << r.output;
    std::string demo = Slurp(cube + "/demos/ch12_textured_cube.cpp");
    EXPECT_NE(demo.find(".id = \"textured-cube\""), std::string::npos);
    EXPECT_FALSE(Slurp(cube + "/demos/kit/Cube.h").empty()) << "the helper it includes is missing";
    EXPECT_NE(Slurp(cube + "/CMakeLists.txt").find("find_package(abinitio REQUIRED"), std::string::npos);
    EXPECT_NE(Slurp(cube + "/main.cpp").find("abinitio::Main(argc, argv)"), std::string::npos);
    std::string test = Slurp(cube + "/test.cpp");
    EXPECT_NE(test.find("as when the project was made"), std::string::npos) << "no measured probes";
    EXPECT_NE(Slurp(cube + "/README.md").find("ctest --test-dir build"), std::string::npos);
    for (const char *file : {"CMakeLists.txt", "main.cpp", "test.cpp", "README.md"})
        EXPECT_EQ(Slurp(cube + "/" + file).find("@PROJECT@"), std::string::npos) << file;
    ASSERT_EQ(Tool("new " + ray + " --from raytrace").code, 0);
    EXPECT_FALSE(Slurp(ray + "/demos/shaders/raytrace.glsl").empty()) << "the shader it embeds is missing";
}

TEST(ToolNew, BookProgramHasItsOwnMainWindowAndBookHeaders) {
    std::string dir = FreshFolder("book");
    Result r = Tool("new " + dir + " --book");
    ASSERT_EQ(r.code, 0) << r.output;
    std::string main = Slurp(dir + "/main.cpp");
    for (const char *part : {"int main(", "#include <glad.h>", "#include <GLFW/glfw3.h>", "\"GLXtras.h\"",
                             "glfwCreateWindow", "LinkProgramViaCode", "--screenshot"})
        EXPECT_NE(main.find(part), std::string::npos) << part;
    EXPECT_NE(Slurp(dir + "/test.cpp").find("xvfb-run"), std::string::npos);
}

TEST(ToolNew, NeverWritesIntoAFolderWithFiles) {
    std::string dir = FreshFolder("busy");
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/main.cpp") << "mine";
    Result r = Tool("new " + dir);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("not empty"), std::string::npos) << r.output;
    EXPECT_EQ(Slurp(dir + "/main.cpp"), "mine");
    EXPECT_FALSE(std::filesystem::exists(dir + "/CMakeLists.txt"));
}

// abinitio bench on the chessboard demo with args, stdout alone (so that --json is the JSON alone);
// it must succeed.
Result BenchChessboard(const std::string &args) {
    Result r = Tool("bench chessboard " + args, "", false);
    EXPECT_EQ(r.code, 0) << r.output;
    return r;
}

// A result's times as bench prints them: a median above 0 and a p95 never below it.
void ExpectTimes(const std::string &median, const std::string &p95, const std::string &where) {
    EXPECT_GT(std::stod(median), 0) << where;
    EXPECT_GE(std::stod(p95), std::stod(median)) << where;
}

// bench: a header, then one line per variant: name, median and p95 milliseconds, fps, renderer;
// progress on stderr; 1 / median is the fps.
TEST(Tool, BenchPrintsOneTimedLinePerVariant) {
    Result r = BenchChessboard("--size 32x32 --frames 4");
    EXPECT_NE(r.output.find("median ms"), std::string::npos) << r.output;
    std::regex row(R"(\n(chessboard(:\w+)?) +([0-9.]+) +([0-9.]+) +([0-9.]+)  (\S.*))");
    int rows = 0;
    for (std::sregex_iterator m(r.output.begin(), r.output.end(), row), end; m != end; ++m, ++rows) {
        ExpectTimes((*m)[3], (*m)[4], (*m)[0]);
        EXPECT_NEAR(1000 / std::stod((*m)[5]), std::stod((*m)[3]), 0.001) << (*m)[0];  // median to 3 decimals
        EXPECT_FALSE((*m)[6].str().empty());
    }
    EXPECT_EQ(rows, 1 + int(FindDemo("chessboard")->variants.size())) << r.output;
    EXPECT_NE(Tool("bench chessboard --size 32x32 --frames 2").output.find("[1/4] chessboard"),
              std::string::npos)
        << "no progress on stderr";
}

// bench --json: one object for scripts, with the size, frame count and a result per variant asked for.
TEST(Tool, BenchJsonHasTheTimesOfTheVariantAskedFor) {
    Result r = BenchChessboard("--variant checker --size 48x32 --frames 3 --json");
    ASSERT_FALSE(r.output.empty());
    EXPECT_EQ(r.output.front(), '{') << "stdout must be the JSON alone: " << r.output;
    std::regex object(
        R"(^\{"width": 48, "height": 32, "frames": 3, "warmup": \d+, "results": \[\n  \{"id": "chessboard", "variant": "checker", "median_ms": ([0-9.]+), "p95_ms": ([0-9.]+), "fps": ([0-9.]+), "renderer": "[^"]+"\}\n\]\}\n$)");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.output, m, object)) << r.output;
    ExpectTimes(m[1], m[2], r.output);
}

}  // namespace
}  // namespace abinitio::test
