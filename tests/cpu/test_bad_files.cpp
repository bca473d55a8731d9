// Every file reader given what is not a readable file of sane size: a FIFO (which must not block
// open()), a folder, a device such as /dev/zero (which must not be read without end), and counts or
// image headers that declare more than the file can hold (which must not allocate first).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <thread>

#include "TempDir.h"
#include "abinitio/BezierPatch.h"
#include "abinitio/Events.h"
#include "abinitio/FileCheck.h"
#include "abinitio/Image.h"
#include "abinitio/MeshIO.h"
#include "abinitio/SceneFile.h"

using namespace abinitio;
namespace fs = std::filesystem;

namespace {

// A fresh folder (TempDir) holding one FIFO (named pipe), removed at the end.
struct BadPaths : test::TempDir {
    fs::path fifo = path / "pipe";
    BadPaths() { EXPECT_EQ(mkfifo(fifo.c_str(), 0600), 0); }
};

// Runs read (which returns the reader's result and sets its message) with a deadline. A reader that
// blocks or reads without end would hang the whole suite, so past the deadline this test program
// stops with a failure message rather than wait.
bool ReadWithin(const std::string &what, std::function<bool(std::string &)> read, std::string &error) {
    auto done = std::make_shared<std::promise<bool>>();
    auto message = std::make_shared<std::string>();
    std::future<bool> result = done->get_future();
    std::thread([=] { done->set_value(read(*message)); }).detach();
    if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
        std::fprintf(stderr, "FAILED: reading %s did not return within 10 s (blocked or unbounded)\n",
                     what.c_str());
        std::_Exit(1);
    }
    bool ok = result.get();
    error = *message;
    return ok;
}

// Each reader, as one call on a path.
struct Reader {
    const char *name;
    std::function<bool(const std::string &, std::string &)> read;
};

std::vector<Reader> Readers() {
    return {
        {"obj",
         [](const std::string &p, std::string &e) {
             MeshData mesh;
             return ReadAsciiObj(p, mesh, &e);
         }},
        {"stl",
         [](const std::string &p, std::string &e) {
             std::vector<vec3> points, normals;
             return ReadSTL(p, points, normals, &e);
         }},
        {"scene",
         [](const std::string &p, std::string &e) {
             std::vector<SceneEntry> entries;
             return SceneFile::Read(p, &entries, &e);
         }},
        {"events",
         [](const std::string &p, std::string &e) {
             std::vector<Event> events;
             return LoadEvents(p, events, &e);
         }},
        {"patches",
         [](const std::string &p, std::string &e) {
             std::vector<BezierPatch> patches;
             return ReadBezierPatches(p, patches, &e);
         }},
        {"image",
         [](const std::string &p, std::string &e) {
             Image image;
             return ReadImage(p, image, &e);
         }},
    };
}

TEST(BadFiles, FifoIsRefusedWithoutBlocking) {
    BadPaths paths;
    for (const Reader &r : Readers()) {
        std::string error;
        std::string path = paths.fifo.string();
        EXPECT_FALSE(ReadWithin(
            std::string(r.name) + " from a FIFO", [&](std::string &e) { return r.read(path, e); }, error))
            << r.name;
        EXPECT_NE(error.find(path), std::string::npos) << r.name << ": " << error;
        EXPECT_NE(error.find("FIFO"), std::string::npos) << r.name << ": " << error;
    }
}

TEST(BadFiles, FolderIsRefusedAsAFolder) {
    BadPaths paths;
    for (const Reader &r : Readers()) {
        std::string error;
        std::string path = paths.path.string();
        EXPECT_FALSE(ReadWithin(
            std::string(r.name) + " from a folder", [&](std::string &e) { return r.read(path, e); }, error))
            << r.name;
        EXPECT_NE(error.find(path), std::string::npos) << r.name << ": " << error;
        EXPECT_NE(error.find("folder"), std::string::npos) << r.name << ": " << error;
    }
}

TEST(BadFiles, EndlessDeviceIsRefused) {
    for (const Reader &r : Readers()) {
        std::string error;
        EXPECT_FALSE(ReadWithin(
            std::string(r.name) + " from /dev/zero", [&](std::string &e) { return r.read("/dev/zero", e); },
            error))
            << r.name;
        EXPECT_NE(error.find("/dev/zero"), std::string::npos) << r.name << ": " << error;
        EXPECT_NE(error.find("not a regular file"), std::string::npos) << r.name << ": " << error;
    }
}

TEST(BadFiles, PatchCountBeyondTheFileAllocatesNothing) {
    // 2147483647 patches would ask for 412 GB (bad_alloc) if the count sized a vector first.
    BadPaths paths;
    std::string file = paths.Write("huge.bpt", "2147483647\n3 3\n0 0 0\n");
    std::vector<BezierPatch> patches;
    std::string error;
    EXPECT_FALSE(ReadBezierPatches(file, patches, &error));
    EXPECT_NE(error.find(file), std::string::npos) << error;
    EXPECT_NE(error.find("ends within patch 1"), std::string::npos) << error;
    file = paths.Write("huge2.bpt", "100000000\n");
    EXPECT_FALSE(ReadBezierPatches(file, patches, &error));
    EXPECT_NE(error.find("ends after 0 of 100000000 patches"), std::string::npos) << error;
    EXPECT_TRUE(patches.empty());
}

// The CRC-32 of a PNG chunk's type and data (PNG's own, which libpng checks).
uint32_t PngCrc(const std::string &bytes) {
    uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char c : bytes) {
        crc ^= c;
        for (int k = 0; k < 8; k++) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1)));
    }
    return crc ^ 0xFFFFFFFFu;
}

// A PNG signature and IHDR chunk declaring width x height RGBA pixels, then a tiny IDAT (a zlib
// header, no data) and IEND, each chunk with its right CRC.
std::string PngHeader(uint32_t width, uint32_t height) {
    auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
    auto chunk = [&](const std::string &type, const std::string &data) {
        return be32(uint32_t(data.size())) + type + data + be32(PngCrc(type + data));
    };
    return "\x89PNG\r\n\x1a\n" + chunk("IHDR", be32(width) + be32(height) + std::string{8, 6, 0, 0, 0}) +
           chunk("IDAT", std::string{0x78, 0x01}) + chunk("IEND", "");
}

TEST(BadFiles, ImageHeaderBeyondThePixelLimitIsRefusedBeforeDecoding) {
    BadPaths paths;
    Image image;
    std::string error;
    // 12000 x 12000 passes stb's own 1 GB check; 20000 x 100 is wider than any texture may be.
    for (auto [w, h] : {std::pair{12000u, 12000u}, std::pair{20000u, 100u}}) {
        std::string file = paths.Write("big.png", PngHeader(w, h));
        EXPECT_FALSE(ReadImage(file, image, &error));
        EXPECT_NE(error.find(file), std::string::npos) << error;
        EXPECT_NE(error.find(std::to_string(w) + " x " + std::to_string(h)), std::string::npos) << error;
        EXPECT_NE(error.find("limit"), std::string::npos) << error;
    }
}

// A header within the pixel limit (256 MB of pixels) that its file is far too small to fill: refused
// before the pixels are allocated, whichever decoder reads it.
TEST(BadFiles, ImageHeaderBeyondWhatTheFileCanHoldIsRefusedBeforeDecoding) {
    BadPaths paths;
    Image image;
    std::string error;
    std::string png = PngHeader(16384, 4096);
    std::string file = paths.Write("big.png", png);
    EXPECT_FALSE(ReadImage(file, image, &error));
    EXPECT_NE(error.find(file + ": its header declares 16384 x 4096 pixels, more than a file of " +
                         std::to_string(png.size()) + " bytes can hold"),
              std::string::npos)
        << error;
    // a real baseline JPEG whose frame header (after its FF C0 marker: length, precision, height,
    // width) is made to say 8000 x 8000
    std::ifstream in(ABINITIO_SOURCE_DIR "/tests/data/image_small.jpg", std::ios::binary);
    std::string jpeg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t sof = jpeg.find("\xFF\xC0");
    ASSERT_NE(sof, std::string::npos);
    for (size_t at : {sof + 5, sof + 7}) jpeg[at] = char(8000 >> 8), jpeg[at + 1] = char(8000 & 0xFF);
    file = paths.Write("big.jpg", jpeg);
    EXPECT_FALSE(ReadImage(file, image, &error));
    EXPECT_NE(error.find(file + ": its header declares 8000 x 8000 pixels, more than a file of " +
                         std::to_string(jpeg.size()) + " bytes can hold"),
              std::string::npos)
        << error;
    EXPECT_TRUE(image.Empty());
}

TEST(BadFiles, ImageFailuresSayInWordsWhatIsWrong) {
    BadPaths paths;
    Image image;
    std::string error;
    std::string file = paths.Write("text.png", "not a png at all");
    EXPECT_FALSE(ReadImage(file, image, &error));
    EXPECT_NE(error.find(file + ": it is not an image"), std::string::npos) << error;
    file = paths.Write("empty.png", "");
    EXPECT_FALSE(ReadImage(file, image, &error));
    EXPECT_NE(error.find(file + ": the file is empty"), std::string::npos) << error;
    file = paths.Write("truncated.png", PngHeader(4, 4));  // a small header whose data is not there
    EXPECT_FALSE(ReadImage(file, image, &error));
    EXPECT_NE(error.find(file + ": its PNG data is corrupt: "), std::string::npos) << error;
    file = paths.Write("text.bmp", "BM not a bitmap");  // stb's formats: its word, in words
    EXPECT_FALSE(ReadImage(file, image, &error));
    EXPECT_NE(error.find(file + ": "), std::string::npos) << error;
    EXPECT_NE(error.find("(stb: "), std::string::npos) << error;
}

TEST(BadFiles, EventsScriptBeyondTheLimitsIsRefused) {
    BadPaths paths;
    std::string many;
    for (size_t i = 0; i <= kMaxEvents; i++) many += "0 key A\n";
    std::string file = paths.Write("many.events", many);
    std::vector<Event> events;
    std::string error;
    EXPECT_FALSE(LoadEvents(file, events, &error));
    EXPECT_NE(error.find(file), std::string::npos) << error;
    EXPECT_NE(error.find("more than " + std::to_string(kMaxEvents) + " events"), std::string::npos) << error;
    std::string big(kMaxEventsFileBytes + 1, '#');
    file = paths.Write("big.events", big);
    EXPECT_FALSE(LoadEvents(file, events, &error));
    EXPECT_NE(error.find(file), std::string::npos) << error;
    EXPECT_NE(error.find("more than the"), std::string::npos) << error;
}

}  // namespace
