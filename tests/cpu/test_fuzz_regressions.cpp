// The inputs the fuzzers (fuzz/) found crashing or breaking a reader's promise, kept in
// tests/data/fuzz-regressions/ and read here as the harness read them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "abinitio/Image.h"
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
