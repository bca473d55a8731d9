// The scene file of the multiple-meshes exercise (sec 15.7, SceneFile.h): a round trip keeps every
// path, colour and matrix bit for bit; malformed input is reported as file:line and never touches the
// output; a write that cannot happen fails with a message and leaves the existing file as it was; and
// the ray-triangle picking the demo uses finds the nearest hit under toWorld.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "abinitio/SceneFile.h"

namespace abinitio {
namespace {

std::string TempDir() {
    std::string dir =
        (std::filesystem::temp_directory_path() / ("abinitio-scene-test-" + std::to_string(getpid())))
            .string();
    std::filesystem::create_directories(dir);
    return dir;
}

std::string Slurp(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<SceneEntry> Sample() {
    SceneEntry a{"/assets/meshes/spot/spot_triangulated.obj", "", vec3(.85f, .22f, .2f),
                 Translate(-1.2f, 0, 0) * RotateY(150) * Scale(.55f)};
    SceneEntry b{"relative dir/with \"quotes\" and \\ slash.stl", "/textures/uv test.png",
                 vec3(0, 1, 1.f / 3), RotateX(33.3f) * Translate(1e-7f, -12345.678f, 3)};
    return {a, b};
}

TEST(SceneFile, RoundTripKeepsEveryFieldExactly) {
    std::vector<SceneEntry> in = Sample(), out;
    std::string error, text = SceneFile::Format(in);
    EXPECT_EQ(text.rfind("abinitio-scene 1\n", 0), 0u) << "no version header:\n" << text;
    ASSERT_TRUE(SceneFile::Parse(text, "x.scene", &out, &error)) << error << "\n" << text;
    ASSERT_EQ(out.size(), in.size());
    for (size_t i = 0; i < in.size(); i++) {
        EXPECT_EQ(out[i].mesh, in[i].mesh);
        EXPECT_EQ(out[i].texture, in[i].texture);
        EXPECT_EQ(out[i].color, in[i].color);
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) EXPECT_EQ(out[i].toWorld[r][c], in[i].toWorld[r][c]) << r << "," << c;
    }
    EXPECT_EQ(out[0].line, 3) << "entries should know their line (header and comment come first)";
    // Through a file too, and an empty scene is a valid scene.
    std::string path = TempDir() + "/round.scene";
    ASSERT_TRUE(SceneFile::Write(path, in, &error)) << error;
    out.clear();
    ASSERT_TRUE(SceneFile::Read(path, &out, &error)) << error;
    EXPECT_EQ(out.size(), 2u);
    ASSERT_TRUE(SceneFile::Write(path, {}, &error)) << error;
    ASSERT_TRUE(SceneFile::Read(path, &out, &error)) << error;
    EXPECT_TRUE(out.empty());
    std::filesystem::remove_all(TempDir());
}

TEST(SceneFile, MalformedLinesGiveFileAndLineAndLeaveTheOutputUntouched) {
    std::string good = SceneFile::Format(Sample());
    std::string entry = good.substr(good.find('\n', good.find('\n') + 1) + 1);  // the first entry line
    entry = entry.substr(0, entry.find('\n'));
    struct Case {
        std::string text;
        int line;
        std::string says;
    } cases[] = {
        {"", 1, "header"},
        {"hello world\n", 1, "not a scene file"},
        {"abinitio-scene 7\n", 1, "version"},
        {"abinitio-scene 1\n\n" + entry + " 5\n", 3, "21 fields"},
        {"abinitio-scene 1\n" + entry + "\n\"a.obj\" - 1 1 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 x\n", 3, "'x'"},
        {"abinitio-scene 1\n\"a.obj\" - 1 nan 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n", 2, "finite"},
        {"abinitio-scene 1\n\"a.obj\" - 1 2 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n", 2, "0..1"},
        {"abinitio-scene 1\n\"a.obj - 1 1 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n", 2, "unterminated"},
        {"abinitio-scene 1\n\"\" - 1 1 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n", 2, "empty mesh path"},
        {"abinitio-scene 1\n\"a\x01.obj\" - 1 1 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n", 2, "control character"},
        {"abinitio-scene 1\n\"a.obj\" \"t\tx.png\" 1 1 1 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n", 2,
         "control character (code 9)"},
    };
    for (const Case &c : cases) {
        std::vector<SceneEntry> out = Sample();
        std::string error;
        EXPECT_FALSE(SceneFile::Parse(c.text, "dir/bad.scene", &out, &error)) << c.text;
        std::string where = "dir/bad.scene:" + std::to_string(c.line) + ":";
        EXPECT_EQ(error.rfind(where, 0), 0u) << "expected '" << where << "' in: " << error;
        EXPECT_NE(error.find(c.says), std::string::npos) << error;
        ASSERT_EQ(out.size(), 2u) << "a failed parse changed the output";
        EXPECT_EQ(out[1].mesh, Sample()[1].mesh);
    }
    // A missing file names itself.
    std::vector<SceneEntry> out = Sample();
    std::string error;
    EXPECT_FALSE(SceneFile::Read("/nonexistent/folder/x.scene", &out, &error));
    EXPECT_NE(error.find("/nonexistent/folder/x.scene"), std::string::npos) << error;
    EXPECT_EQ(out.size(), 2u);
}

// A path holding a newline would be written and then could not be read back: Write refuses it.
TEST(SceneFile, WriteRefusesPathsItCouldNotReadBack) {
    std::string path = testing::TempDir() + "abinitio_control.scene", error;
    std::remove(path.c_str());
    std::vector<SceneEntry> entries = Sample();
    entries[1].mesh = "two\nlines.obj";
    EXPECT_FALSE(SceneFile::Write(path, entries, &error));
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find("control character"), std::string::npos) << error;
    EXPECT_FALSE(std::ifstream(path)) << "nothing may be written";
}

// Saving through a symbolic link writes the link's target and keeps the link.
TEST(SceneFile, WriteThroughASymlinkWritesItsTarget) {
    std::string dir = testing::TempDir(), error;
    std::string real = dir + "abinitio_real.scene", link = dir + "abinitio_link.scene";
    std::remove(real.c_str());
    std::remove(link.c_str());
    ASSERT_TRUE(SceneFile::Write(real, {Sample()[0]}, &error)) << error;
    ASSERT_EQ(symlink(real.c_str(), link.c_str()), 0);
    ASSERT_TRUE(SceneFile::Write(link, Sample(), &error)) << error;
    EXPECT_TRUE(std::filesystem::is_symlink(link)) << "the link was replaced by a regular file";
    std::vector<SceneEntry> back;
    ASSERT_TRUE(SceneFile::Read(real, &back, &error)) << error;
    EXPECT_EQ(back.size(), 2u) << "the target was not written";
    std::remove(link.c_str());
    std::remove(real.c_str());
}

// A save killed mid-write leaves ".NAME.XXXXXX" beside NAME: the next save removes it, but not a
// temporary that another save may be writing right now.
TEST(SceneFile, WriteRemovesStaleTemporariesOfThatScene) {
    namespace fs = std::filesystem;
    fs::path dir = fs::path(testing::TempDir()) / ("abinitio_stale_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string scene = (dir / "x.scene").string(), stale = (dir / ".x.scene.Ab12Cd").string(),
                fresh = (dir / ".x.scene.Ef34Gh").string(), other = (dir / ".y.scene.Ij56Kl").string();
    for (const std::string &f : {stale, fresh, other}) std::ofstream(f) << "abinitio-scene 1\n";
    auto hourAgo = fs::file_time_type::clock::now() - std::chrono::hours(1);
    fs::last_write_time(stale, hourAgo);
    fs::last_write_time(other, hourAgo);
    std::string error;
    ASSERT_TRUE(SceneFile::Write(scene, Sample(), &error)) << error;
    EXPECT_FALSE(fs::exists(stale)) << "a stale temporary of x.scene was left";
    EXPECT_TRUE(fs::exists(fresh)) << "a temporary another save may be writing was removed";
    EXPECT_TRUE(fs::exists(other)) << "another scene's temporary was removed";
    fs::remove_all(dir);
}

TEST(SceneFile, FailedWriteLeavesTheExistingFileIntact) {
    std::string dir = TempDir() + "/locked", path = dir + "/keep.scene", error;
    std::filesystem::create_directories(dir);
    ASSERT_TRUE(SceneFile::Write(path, Sample(), &error)) << error;
    std::string before = Slurp(path);
    ASSERT_FALSE(before.empty());
    // The folder made read-only: no temporary file can be made beside the target, so nothing changes.
    ASSERT_EQ(chmod(dir.c_str(), 0555), 0);
    bool rootCanWrite = access(dir.c_str(), W_OK) == 0;  // root ignores permissions
    if (!rootCanWrite) {
        EXPECT_FALSE(SceneFile::Write(path, {}, &error));
        EXPECT_NE(error.find(path), std::string::npos) << error;
        EXPECT_EQ(Slurp(path), before) << "a failed write changed the existing scene";
    }
    chmod(dir.c_str(), 0755);
    // A folder that does not exist cannot be written either (whoever runs this).
    std::string nowhere = dir + "/no/such/folder/x.scene";
    EXPECT_FALSE(SceneFile::Write(nowhere, Sample(), &error));
    EXPECT_NE(error.find(nowhere), std::string::npos) << error;
    // The target is a folder: rename cannot replace it; the write fails and leaves no temporary behind.
    std::filesystem::create_directories(dir + "/afolder.scene");
    EXPECT_FALSE(SceneFile::Write(dir + "/afolder.scene", Sample(), &error));
    EXPECT_NE(error.find("afolder.scene"), std::string::npos) << error;
    for (auto &f : std::filesystem::directory_iterator(dir))
        EXPECT_FALSE(f.path().filename().string().starts_with(".")) << "temporary left behind: " << f.path();
    EXPECT_EQ(Slurp(path), before);
    // A folder even root cannot create files in.
    if (std::filesystem::is_directory("/proc")) {
        EXPECT_FALSE(SceneFile::Write("/proc/abinitio.scene", Sample(), &error));
        EXPECT_NE(error.find("/proc/abinitio.scene"), std::string::npos) << error;
    }
    std::filesystem::remove_all(TempDir());
    if (rootCanWrite) std::printf("(running as root: the read-only folder case was not checked)\n");
}

TEST(SceneFile, DefaultPathComesFromTheEnvironment) {
    setenv("ABINITIO_SCENE", "/tmp/elsewhere.scene", 1);
    EXPECT_EQ(SceneFile::DefaultPath(), "/tmp/elsewhere.scene");
    unsetenv("ABINITIO_SCENE");
    EXPECT_EQ(SceneFile::DefaultPath(), "abinitio.scene");
}

TEST(RayMeshDistance, NearestHitUnderToWorld) {
    // A unit square in z = 0, two triangles.
    std::vector<vec3> points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    std::vector<int3> triangles = {{0, 1, 2}, {0, 2, 3}};
    vec3 eye(0, 0, 10), down(0, 0, -1);
    EXPECT_NEAR(RayMeshDistance(eye, down, points, triangles, mat4()), 10, 1e-5);
    // Moved by toWorld: hit nearer, and a ray that hit before now misses.
    EXPECT_NEAR(RayMeshDistance(eye, down, points, triangles, Translate(0, 0, 4)), 6, 1e-5);
    EXPECT_LT(RayMeshDistance(vec3(.5f, .5f, 10), down, points, triangles, Translate(3, 0, 0)), 0);
    EXPECT_NEAR(RayMeshDistance(vec3(3.5f, .5f, 10), down, points, triangles, Translate(3, 0, 0)), 10, 1e-5);
    // Scaled: the corner at (1.9, 1.9) is inside only when scaled by 2.
    EXPECT_LT(RayMeshDistance(vec3(1.9f, 1.9f, 10), down, points, triangles, mat4()), 0);
    EXPECT_GT(RayMeshDistance(vec3(1.9f, 1.9f, 10), down, points, triangles, Scale(2)), 0);
    // Two layers: the nearer one wins whichever order the triangles come in; behind the origin is no hit.
    std::vector<vec3> two = points;
    for (vec3 p : points) two.push_back(p + vec3(0, 0, 5));
    std::vector<int3> far = {{0, 1, 2}}, near = {{4, 5, 6}};
    std::vector<int3> farFirst = {{0, 1, 2}, {4, 5, 6}}, nearFirst = {{4, 5, 6}, {0, 1, 2}};
    vec3 o(.5f, -.5f, 10);
    EXPECT_NEAR(RayMeshDistance(o, down, two, farFirst, mat4()), 5, 1e-5);
    EXPECT_NEAR(RayMeshDistance(o, down, two, nearFirst, mat4()), 5, 1e-5);
    EXPECT_LT(RayMeshDistance(vec3(.5f, -.5f, 2), vec3(0, 0, 1), two, far, mat4()), 0);
}

}  // namespace
}  // namespace abinitio
