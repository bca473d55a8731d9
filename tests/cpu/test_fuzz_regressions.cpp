// The inputs the fuzzers (fuzz/) found crashing or breaking a reader's promise, kept in
// tests/data/fuzz-regressions/ and read here as the harness read them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "abinitio/Image.h"
#include "abinitio/MeshIO.h"
#include "abinitio/SceneFile.h"

using namespace abinitio;

namespace {

const std::string kDir = ABINITIO_SOURCE_DIR "/tests/data/fuzz-regressions/";

// The bytes of a regression input.
std::string Bytes(const std::string &name) {
    std::ifstream in(kDir + name, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_TRUE(in.good() || in.eof()) << name;
    return text.str();
}

}  // namespace

TEST(FuzzRegressions, SceneWithAControlCharacterOutsideQuotesIsRefused) {
    // fuzz_scene: an unquoted word holding DEL (0x7f) was accepted, but Format quotes it and the
    // quoted form is refused, so the scene read but could not be saved and read back
    std::vector<SceneEntry> entries;
    std::string error;
    EXPECT_FALSE(
        SceneFile::Parse(Bytes("scene_unquoted_control_character.scene"), "fuzz.scene", &entries, &error));
    EXPECT_NE(error.find("fuzz.scene:3: "), std::string::npos) << error;
    EXPECT_NE(error.find("control character (code 127)"), std::string::npos) << error;
    EXPECT_TRUE(entries.empty());
}

TEST(FuzzRegressions, JpegStartAfterFillBytesGoesToLibjpegNotStb) {
    // fuzz_image: "FF FF D8 ..." is a JPEG to stb (which skips fill bytes) but missed the JPEG
    // signature check, so stb decoded it and wrote past its Huffman table (stb issue 1291 again)
    Image image;
    std::string error, path = kDir + "image_fill_bytes_before_jpeg_start.jpg";
    EXPECT_FALSE(ReadImage(path, image, &error));
    EXPECT_NE(error.find(path + ": its JPEG data is corrupt: Not a JPEG file"), std::string::npos) << error;
}

TEST(FuzzRegressions, TgaDeclaringMorePixelsThanItHoldsIsRefusedBeforeDecoding) {
    // fuzz_image: 74 bytes whose header declares millions of run-length pixels, decoded for seconds
    // into a quarter of a gigabyte
    Image image;
    std::string error, path = kDir + "image_tga_declaring_more_pixels_than_it_holds.tga";
    EXPECT_FALSE(ReadImage(path, image, &error));
    EXPECT_NE(error.find(path + ": its header declares "), std::string::npos) << error;
    EXPECT_NE(error.find("more than a file of 74 bytes can hold"), std::string::npos) << error;
}

// Seconds within which a reader must finish the input the ear-clipping test below builds: it took
// 5 s of CPU (this project's shared 2-core machine, optimised build) before the work was bounded;
// AddressSanitizer's slower arithmetic gets more room.
#if defined(__SANITIZE_ADDRESS__)
constexpr double kEarClippingSeconds = 3;
#else
constexpr double kEarClippingSeconds = 1;
#endif

TEST(FuzzRegressions, FaceWithFewEarsIsTriangulatedWithBoundedWork) {
    // fuzz_obj: a face of 4116 corners over 16 points, repeated, has almost no true ears: ear clipping
    // scanned the whole ring, testing each corner against every reflex one, for each cut (12 s under
    // the fuzzer). The face is read as the fuzzer read it, then with its corners repeated 4 times.
    // _2: a face of 4421 corners the fuzzer found after the first bound (3e7 tests: 3 s under ASan).
    std::string text = Bytes("obj_face_with_few_ears.obj"), longer;
    std::istringstream lines(text);
    size_t most = 0;  // triangles of the larger read
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("f ", 0) == 0) {
            std::string rest = line.substr(2);
            line = "f " + rest + " " + rest + " " + rest + " " + rest;
        }
        longer += line + "\n";
    }
    std::string path = (std::filesystem::temp_directory_path() /
                        ("abinitio_few_ears_" + std::to_string(::getpid()) + ".obj"))
                           .string();
    std::ofstream(path, std::ios::binary) << longer;
    for (const std::string &file :
         {kDir + "obj_face_with_few_ears.obj", kDir + "obj_face_with_few_ears_2.obj", path}) {
        MeshData mesh;
        std::string error;
        auto start = std::chrono::steady_clock::now();
        bool ok = ReadAsciiObj(file, mesh, &error);
        double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_LT(seconds, kEarClippingSeconds) << file;
        if (ok)
            most = std::max(most, mesh.triangles.size());
        else
            EXPECT_NE(error.find(file), std::string::npos) << error;
    }
    std::remove(path.c_str());
    EXPECT_GT(most, 4 * 4000u) << "the repeated face was not triangulated";
}
