// Clock.h: the demos' clock; steady (never CPU time), and fixable so headless renders are exact.
#pragma once
#include <chrono>

namespace abinitio {

// Seconds since Reset(), from std::chrono::steady_clock, unless Fix() pinned the time.
class Clock {
public:
    Clock() { Reset(); }
    void Reset() { start = std::chrono::steady_clock::now(); }
    // Pins the clock to t seconds (tests and headless renders); a negative t releases it.
    void Fix(double t) { fixed = t; }
    bool IsFixed() const { return fixed >= 0; }
    double Now() const {
        if (fixed >= 0) return fixed;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

private:
    std::chrono::steady_clock::time_point start;
    double fixed = -1;
};

}  // namespace abinitio
