// main.cpp: bench_cpu's main: Google Benchmark's, then the ratios of Ratios.h. Runs the benchmarks with
// transparent huge pages turned off for the whole process when ABINITIO_BENCH_NO_THP is set, to show
// what the readers' huge-page hint (MeshFile.h: ReserveLarge) is worth.
#include <benchmark/benchmark.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

#include "Ratios.h"

namespace abinitio::bench {

namespace {

// One registered ratio.
struct Ratio {
    std::string ours, peer, what;
    double goal;
};

// The registered ratios (a function's static, so registration at static-initialization time is safe).
std::vector<Ratio> &Ratios() {
    static std::vector<Ratio> ratios;
    return ratios;
}

// The console reporter, also keeping every run's time and counters by benchmark name.
class KeepingReporter : public benchmark::ConsoleReporter {
public:
    std::map<std::string, std::map<std::string, std::vector<double>>> values;

    // Reports the runs as usual and keeps their values.
    void ReportRuns(const std::vector<Run> &runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run &run : runs) {
            if (run.error_occurred || run.run_type != Run::RT_Iteration) continue;
            auto &kept = values[run.run_name.str()];
            kept["time"].push_back(run.GetAdjustedRealTime());
            for (const auto &[name, counter] : run.counters) kept[name].push_back(counter.value);
        }
    }

    // The median of a benchmark's kept values of `what`, or -1.
    double Median(const std::string &name, const std::string &what) {
        auto b = values.find(name);
        if (b == values.end() || !b->second.count(what)) return -1;
        std::vector<double> v = b->second[what];
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    }
};

}  // namespace

// Adds a ratio to print after the runs.
void RegisterRatio(const std::string &ours, const std::string &peer, double goal, const std::string &what) {
    Ratios().push_back({ours, peer, what, goal});
}

}  // namespace abinitio::bench

// Runs the benchmarks, then prints the ratios of those that ran with their peers.
int main(int argc, char **argv) {
    using namespace abinitio::bench;
    if (std::getenv("ABINITIO_BENCH_NO_THP")) prctl(PR_SET_THP_DISABLE, 1, 0, 0, 0);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    KeepingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    bool header = false;
    for (const Ratio &r : Ratios()) {
        double a = reporter.Median(r.ours, r.what), b = reporter.Median(r.peer, r.what);
        if (a < 0 || b <= 0) continue;
        if (!header)
            std::printf("\nratios (medians of this run; the machine may be shared):\n"), header = true;
        std::printf("  %-40s / %-34s %-12s %6.2f  (goal <= %.2f: %s)\n", r.ours.c_str(), r.peer.c_str(),
                    r.what.c_str(), a / b, r.goal, a / b <= r.goal ? "met" : "NOT met");
    }
    benchmark::Shutdown();
    return 0;
}
