// Ratios.h: benchmarks that have a peer say so here, and bench_cpu's main prints, after the runs, each
// one's time (or a counter, such as peak memory) as a ratio to the peer's beside the goal.
#pragma once
#include <string>

namespace abinitio::bench {

// After the runs, prints value(ours) / value(peer) with the goal (ratio <= goal when lowerIsBetter).
// `what` is "time" (the real time per iteration) or the name of a counter.
void RegisterRatio(const std::string &ours, const std::string &peer, double goal,
                   const std::string &what = "time");

}  // namespace abinitio::bench
