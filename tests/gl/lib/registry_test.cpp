// Walks the demo registry: every demo and variant renders headless with zero GL errors and
// shows something, every demo has a probe test, every picture matches its golden image, and every
// variant looks different from its demo's default.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>

#include "Harness.h"
#include "abinitio/DemoRunner.h"
#include "abinitio/Window.h"

namespace abinitio::test {
namespace {

struct DemoCase {
    std::string id, variant;
};

void PrintTo(const DemoCase &c, std::ostream *os) {
    *os << c.id << (c.variant.empty() ? "" : ":" + c.variant);
}

std::vector<DemoCase> AllCases() {
    std::vector<DemoCase> cases;
    for (const DemoInfo &d : Demos()) {
        cases.push_back({d.id, ""});
        for (const Variant &v : d.variants) cases.push_back({d.id, v.name});
    }
    return cases;
}

std::string CaseName(const testing::TestParamInfo<DemoCase> &info) {
    std::string name = info.param.id + (info.param.variant.empty() ? "" : "_" + info.param.variant);
    for (char &c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

class EveryDemo : public testing::TestWithParam<DemoCase> {};

// Golden images are 128x128 renders at t = 1 s: small enough to keep in git, large enough to see.
constexpr int kGoldenSize = 128;
constexpr double kGoldenTime = 1.0;
constexpr int kTolerance = 16;  // per channel, for other Mesa/LLVM versions and GPUs
constexpr double kMaxFailingFraction = 0.01;

std::string GoldenPath(const DemoCase &c) {
    return std::string(ABINITIO_SOURCE_DIR) + "/tests/golden/" + c.id +
           (c.variant.empty() ? "" : "-" + c.variant) + ".png";
}

TEST_P(EveryDemo, RendersWithoutGLErrors) {
    SKIP_UNLESS_DEMO_CAN_RUN(GetParam().id);
    Image image = Render(GetParam().id, GetParam().variant, 96, 64, 0.5);
    ASSERT_FALSE(image.Empty());
    // Not blank: a demo that draws nothing leaves one colour everywhere — unless it is all one colour by
    // design.
    bool uniformByDesign = GetParam().id == "clear" || GetParam().id == "clear-legacy";
    Rgb first = Pixel(image, 0, 0);
    bool varies = false;
    for (int y = 0; y < image.height && !varies; y++)
        for (int x = 0; x < image.width && !varies; x++) varies = Distance(Pixel(image, x, y), first) > 0;
    EXPECT_TRUE(varies || uniformByDesign) << "the picture is a single colour";
}

// A demo says it animates exactly when its picture changes with time, so that a window showing a
// still one may sleep and an animated one is never left frozen.
TEST_P(EveryDemo, AnimatesExactlyWhenItsPictureChangesWithTime) {
    const DemoCase &c = GetParam();
    SKIP_UNLESS_DEMO_CAN_RUN(c.id);
    Image early = Render(c.id, c.variant, 96, 96, 1), late = Render(c.id, c.variant, 96, 96, 2.3);
    ASSERT_FALSE(early.Empty());
    ASSERT_FALSE(late.Empty());
    bool changes = CompareImages(early, late, 0).failingFraction > 0;
    const DemoInfo &info = *FindDemo(c.id);
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(info.profile, &error)) << error;
    DemoRunner runner;
    ASSERT_TRUE(runner.Start(info, c.variant, 96, 96, &error)) << error;
    EXPECT_EQ(runner.Animating(), changes) << c.id << ":" << c.variant
                                           << (changes ? " changes with time but does not say it animates"
                                                       : " says it animates but its picture holds still");
}

// Set ABINITIO_UPDATE_GOLDEN=1 to rewrite the golden images deliberately (then look at each one).
TEST_P(EveryDemo, MatchesGoldenImage) {
    const DemoCase &c = GetParam();
    if (FindDemo(c.id)->machineDependent) GTEST_SKIP() << c.id << " shows this driver's own strings";
    SKIP_UNLESS_DEMO_CAN_RUN(c.id);
    Image actual = Render(c.id, c.variant, kGoldenSize, kGoldenSize, kGoldenTime);
    ASSERT_FALSE(actual.Empty());
    std::string path = GoldenPath(c), error;
    const char *update = std::getenv("ABINITIO_UPDATE_GOLDEN");
    if (update && *update == '1') {
        ASSERT_TRUE(WritePNG(path, actual, &error)) << error;
        std::printf("updated %s\n", path.c_str());
        return;
    }
    Image expected;
    ASSERT_TRUE(ReadImage(path, expected, &error))
        << error << "\n(no golden image yet? run with ABINITIO_UPDATE_GOLDEN=1 and look at it)";
    ImageDiff diff = CompareImages(actual, expected, kTolerance);
    ASSERT_TRUE(diff.sameSize) << "golden " << path << " is " << expected.width << "x" << expected.height;
    if (diff.failingFraction > kMaxFailingFraction) {
        std::string base = OutputDir() + "/" + CaseName({c, 0});
        WritePNG(base + "-actual.png", actual);
        WritePNG(base + "-diff.png", diff.diff);
        ADD_FAILURE() << c.id << ":" << c.variant << " differs from " << path << ": "
                      << diff.failingFraction * 100 << "% of pixels off by more than " << kTolerance
                      << " (max " << diff.maxDifference << "); see " << base << "-diff.png and -actual.png";
    }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryDemo, testing::ValuesIn(AllCases()), CaseName);

// The variants only (not the defaults).
std::vector<DemoCase> VariantCases() {
    std::vector<DemoCase> cases;
    for (const DemoCase &c : AllCases())
        if (!c.variant.empty()) cases.push_back(c);
    return cases;
}

class EveryVariant : public testing::TestWithParam<DemoCase> {};

// Variants whose start picture is their default's on purpose: the same picture by design (no
// events), or a difference that shows only after the events. Each with the reason.
struct SameAtStart {
    std::string events, why;
};
const std::map<std::string, SameAtStart> kSameAtStart = {
    {"letter:interleaved",
     {"", "the same letter from one interleaved vertex buffer (sec 4.5): it must look the same"}},
    {"textured-face:one-sided",
     {"0.1 key B", "the front is textured either way; B turns the face to its plain back"}},
    {"tri-geo:bipyramid",
     {"0.1 down 128 128; 0.2 move 128 228; 0.3 up 128 228",
      "from the start view the lower apex's faces are hidden behind (only the count in the corner "
      "differs); a drag turns them into view"}},
};

// Mean channel difference between a variant's picture and its demo's default at 256x256, the larger
// of time 0 and 1 s (for a picture that changes with time), after the events.
double DifferenceFromDefault(const DemoCase &c, const std::string &events = "") {
    double difference = 0;
    for (double time : {0.0, 1.0}) {
        Image variant = Render(c.id, c.variant, 256, 256, time, events),
              plain = Render(c.id, "", 256, 256, time, events);
        if (variant.Empty() || plain.Empty()) return 0;
        difference = std::max(difference, MeanDifference(variant, plain));
    }
    return difference;
}

// Every variant shows something its demo's default does not: the mean channel difference is above a
// small threshold, at the start or, for the few listed in kSameAtStart, after the events given there.
TEST_P(EveryVariant, DiffersFromItsDemosDefault) {
    const DemoCase &c = GetParam();
    SKIP_UNLESS_DEMO_CAN_RUN(c.id);
    constexpr double kThreshold = .05;
    std::string name = c.id + ":" + c.variant;
    auto same = kSameAtStart.find(name);
    if (same == kSameAtStart.end()) {
        EXPECT_GT(DifferenceFromDefault(c), kThreshold) << name << " looks like its demo's default";
        return;
    }
    EXPECT_LT(DifferenceFromDefault(c), kThreshold)
        << name << " differs at the start now: " << same->second.why;
    if (!same->second.events.empty()) {
        EXPECT_GT(DifferenceFromDefault(c, same->second.events), kThreshold)
            << name << " looks like its default even after '" << same->second.events << "'";
    }
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryVariant, testing::ValuesIn(VariantCases()), CaseName);

TEST(Registry, EveryDemoHasAProbeTest) {
    for (const DemoInfo &d : Demos())
        EXPECT_TRUE(ProbedDemos().count(d.id))
            << "demo '" << d.id << "' has no PROBE_TEST of what its picture shows";
}

TEST(Registry, IdsAreUniqueAndDescribed) {
    std::set<std::string> ids;
    for (const DemoInfo &d : Demos()) {
        EXPECT_TRUE(ids.insert(d.id).second) << "duplicate id " << d.id;
        EXPECT_FALSE(d.title.empty()) << d.id;
        EXPECT_FALSE(d.section.empty()) << d.id;
        EXPECT_GT(d.chapter, 0) << d.id;
        for (const Variant &v : d.variants) EXPECT_FALSE(v.description.empty()) << d.id << ":" << v.name;
    }
}

// Whether text names one of the keys the app handles for every demo (Tab, H, PageUp/PageDown,
// the arrows, F12, Esc).
bool NamesAnAppKey(const std::string &text) {
    static const std::regex words(R"(\b(tab|page ?up|page ?down|arrows?|f12|esc|escape)\b)",
                                  std::regex::icase);
    static const std::regex help(R"(\bH\b)");
    return std::regex_search(text, words) || std::regex_search(text, help);
}

size_t Count(const std::string &text, const std::string &part) {
    size_t n = 0;
    for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + part.size())) n++;
    return n;
}

// The app lists its own keys once, in the help; a demo's registered keys must leave them out.
TEST(Registry, DemoKeysLeaveTheAppsKeysToTheApp) {
    EXPECT_TRUE(NamesAnAppKey("drag: rotate; Tab: next variant"));  // the check itself can fail
    EXPECT_TRUE(NamesAnAppKey("H: help"));
    EXPECT_TRUE(NamesAnAppKey("PageDown: next demo"));
    EXPECT_FALSE(NamesAnAppKey("shift-drag: move; F / shift-F: wider / narrower field of view"));
    EXPECT_TRUE(NamesAnAppKey(kAppKeys));
    for (const DemoInfo &d : Demos())
        EXPECT_FALSE(NamesAnAppKey(d.keys)) << d.id << "'s .keys names an app-wide key: " << d.keys;
}

// The help (H, and printed when a demo starts) is the registration's title, keys and variants, each
// once, then the app's keys once; Tab appears only with the variants it steps through.
TEST(Registry, HelpTextComesFromTheRegistration) {
    for (const DemoInfo &d : Demos()) {
        std::string text = HelpText(d);
        EXPECT_EQ(Count(text, d.title), 1u) << text;
        if (d.keys.empty()) {
            EXPECT_EQ(Count(text, "keys:"), 0u) << text;
        } else {
            EXPECT_EQ(Count(text, d.keys), 1u) << text;
        }
        for (const Variant &v : d.variants)
            EXPECT_EQ(Count(text, "    " + v.name + ": " + v.description + "\n"), 1u) << text;
        EXPECT_EQ(Count(text, "Tab"), d.variants.empty() ? 0u : 1u) << text;
        EXPECT_EQ(Count(text, kAppKeys), 1u) << text;
    }
}

TEST(Registry, UnknownDemoOrVariantIsAnError) {
    RenderRequest r;
    RenderResult result;
    std::string error;
    r.id = "no-such-demo";
    EXPECT_FALSE(RenderDemo(r, result, &error));
    EXPECT_NE(error.find("no-such-demo"), std::string::npos) << error;
    r.id = "chessboard", r.variant = "no-such-variant";
    EXPECT_FALSE(RenderDemo(r, result, &error));
    EXPECT_NE(error.find("no-such-variant"), std::string::npos) << error;
}

}  // namespace
}  // namespace abinitio::test

namespace abinitio::test {
namespace {

// A minimised window has a zero-size framebuffer: the demo keeps its last size and draws sanely.
TEST(Runner, ZeroSizeResizeIsIgnored) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    RenderTarget target;
    ASSERT_TRUE(target.Create(64, 48, 0, &error)) << error;
    SetDefaultFramebuffer(target.DrawFramebuffer());
    ResetGLErrorCount();
    {
        DemoRunner runner;
        ASSERT_TRUE(runner.Start(*FindDemo("chessboard"), "", 64, 48, &error)) << error;
        runner.Resize(0, 0);
        runner.Resize(0, 30);
        EXPECT_EQ(runner.demo()->Width(), 64);
        EXPECT_EQ(runner.demo()->Height(), 48);
        runner.Display(0);
        runner.Resize(32, 24);
        EXPECT_EQ(runner.demo()->Width(), 32);
    }
    SetDefaultFramebuffer(0);
    EXPECT_EQ(PrintGLErrors(), 0);
    EXPECT_EQ(GLErrorCount(), 0);
}

// Tab steps through the variants and wraps back to the default; shift-Tab goes backwards.
TEST(Runner, TabCyclesVariants) {
    std::string error;
    ASSERT_TRUE(MakeHeadlessContextCurrent(Profile::Core, &error)) << error;
    DemoRunner runner;
    ASSERT_TRUE(runner.Start(*FindDemo("chessboard"), "", 16, 16, &error)) << error;
    Event tab;
    tab.key = Key::Tab;
    std::vector<std::string> seen;
    for (int i = 0; i < 4; i++) {
        runner.Dispatch(tab);
        seen.push_back(runner.demo()->Variant());
    }
    EXPECT_EQ(seen, (std::vector<std::string>{"checker", "circles", "gradient", ""}));
    tab.mods = ModShift;
    runner.Dispatch(tab);
    EXPECT_EQ(runner.demo()->Variant(), "gradient");
}

}  // namespace
}  // namespace abinitio::test
