// RenderDemo's event delivery: a frame before each event at a new time (drags rely on it), but
// events at the same time (within 1 ms) delivered together, so a huge script draws few frames.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "abinitio/Demo.h"
#include "abinitio/Headless.h"

using namespace abinitio;

namespace {

// What the counting demo saw.
struct Seen {
    std::vector<double> frames;
    int keys = 0;
};

// A demo that records its frames' times and counts its keys.
class Counting : public Demo {
public:
    explicit Counting(Seen &seen) : seen(seen) {}
    void Display(double time) override {
        seen.frames.push_back(time);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    void Key(int, int) override { seen.keys++; }

private:
    Seen &seen;
};

// Renders the counting demo with the script and returns what it saw.
Seen RenderCounting(const std::vector<Event> &events, double time) {
    static Seen *current = nullptr;
    static DemoInfo info = [] {
        DemoInfo i;
        i.id = "counting-events";
        i.create = [] { return std::make_unique<Counting>(*current); };
        return i;
    }();
    Seen seen;
    current = &seen;
    RenderRequest request;
    request.info = &info;
    request.width = request.height = 32;
    request.samples = 0;
    request.time = time;
    request.events = events;
    RenderResult result;
    std::string error;
    EXPECT_TRUE(RenderDemo(request, result, &error)) << error;
    return seen;
}

// Key events at the given times.
std::vector<Event> Keys(std::initializer_list<double> times) {
    std::vector<Event> events;
    for (double t : times) {
        Event e;
        e.time = t, e.type = EventType::Key, e.key = 'A';
        events.push_back(e);
    }
    return events;
}

// This process's resident memory in MB (Linux).
double ResidentMB() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
        if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024;
    return 0;
}

}  // namespace

TEST(EventDelivery, AFrameBeforeEachEventAtANewTime) {
    Seen seen = RenderCounting(Keys({0.1, 0.2, 0.3}), 0.5);
    EXPECT_EQ(seen.keys, 3);
    EXPECT_EQ(seen.frames, (std::vector<double>{0.1, 0.2, 0.3, 0.5}));
}

TEST(EventDelivery, EventsAtOneTimeShareAFrame) {
    // 0.1 and 0.1005 are one frame apart at most 1 ms; 0.102 is a new frame
    Seen seen = RenderCounting(Keys({0.1, 0.1, 0.1005, 0.102, 0.102}), 0.5);
    EXPECT_EQ(seen.keys, 5);
    EXPECT_EQ(seen.frames, (std::vector<double>{0.1, 0.102, 0.5}));
}

TEST(EventDelivery, AHundredThousandEventsAreFastWithFlatMemory) {
    // 100k keys in 10 bursts of 10k at one time each: 11 frames, not 100k
    std::vector<Event> events;
    for (int burst = 0; burst < 10; burst++) {
        std::vector<Event> keys = Keys({0.1 * (burst + 1)});
        events.insert(events.end(), 10000, keys[0]);
    }
    RenderCounting(Keys({0.05}), 0.1);  // the context and driver set up before measuring
    double before = ResidentMB();
    auto start = std::chrono::steady_clock::now();
    Seen seen = RenderCounting(events, 2);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(seen.keys, 100000);
    EXPECT_EQ(seen.frames.size(), 11u);
    EXPECT_LT(seconds, 10) << "100k events took " << seconds << " s";
    EXPECT_LT(ResidentMB() - before, 64) << "memory grew with the events";
}
