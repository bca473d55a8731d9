// Every demo's header block has the fields of demos/_template.cpp: the first line names the file and the
// book's section, a description follows, each departure from the book is one line beginning
// "Differs from the book:" (one line per departure, just before the last line), and the block ends with
// "Keys and variants: see the registration below." (issue 7's survey of the demos against the book).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kKeys = "// Keys and variants: see the registration below.";
const std::string kDiffers = "// Differs from the book: ";

// The leading run of `//` lines of a file.
std::vector<std::string> HeaderBlock(const fs::path &file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line) && line.rfind("//", 0) == 0;) lines.push_back(line);
    return lines;
}

// The demo files, demos/ch*.cpp, in name order.
std::vector<fs::path> DemoFiles() {
    std::vector<fs::path> files;
    fs::path dir = fs::path(ABINITIO_SOURCE_DIR) / "demos";
    std::error_code ec;
    for (const auto &entry : fs::directory_iterator(dir, ec)) {
        std::string name = entry.path().filename().string();
        if (name.rfind("ch", 0) == 0 && entry.path().extension() == ".cpp") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(DemoHeaders, EveryDemoHasTheTemplatesHeaderBlock) {
    std::vector<fs::path> files = DemoFiles();
    if (files.empty()) GTEST_SKIP() << "no demos/ch*.cpp under " << ABINITIO_SOURCE_DIR;
    EXPECT_GT(files.size(), 40u) << "fewer demos than the book's chapters hold";
    const std::regex section(R"(\b\d{1,2}\.\d{1,2}\b)");  // a book section such as 4.3 or 19.7
    int departures = 0;
    for (const fs::path &file : files) {
        std::string name = file.filename().string();
        std::vector<std::string> block = HeaderBlock(file);
        ASSERT_GE(block.size(), 3u) << name << ": no header block (title, description, keys line)";
        EXPECT_EQ(block[0].rfind("// " + name + " — ", 0), 0u)
            << name << ": the first line names another file";
        EXPECT_TRUE(std::regex_search(block[0] + block[1], section))
            << name << ": no book section in the title";
        EXPECT_EQ(block.back(), kKeys) << name << ": the block does not end with the keys line";
        // the departures, one line each, come last, just before the keys line
        size_t first = block.size() - 1;
        while (first > 1 && block[first - 1].rfind(kDiffers, 0) == 0) first--;
        for (size_t i = 1; i + 1 < block.size(); i++) {
            bool differs = block[i].find("Differs from the book") != std::string::npos;
            if (i < first) {
                EXPECT_FALSE(differs) << name << ":" << i + 1 << ": a departure line must be one line, "
                                      << "beginning \"" << kDiffers << "\", just before the keys line";
            } else {
                EXPECT_GT(block[i].size(), kDiffers.size() + 10)
                    << name << ":" << i + 1 << ": says no how or why";
                departures++;
            }
        }
        EXPECT_GE(first, 2u) << name << ": no description between the title and the departures";
    }
    EXPECT_GT(departures, 0) << "no demo says how it differs from the book";
}

}  // namespace
