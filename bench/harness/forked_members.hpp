#pragma once
// Runs one job in several forked processes and gathers what each measured: the
// member processes of the DDS benches (ddssync, ddsdepth), each its own participant.
// Fork before any DDS entity exists in the caller: a child inherits no threads.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace aquapool::bench::harness {

// Runs in member `index` of the forked ones; what it returns goes back to the parent.
using MemberJob = std::function<std::vector<double>(std::uint32_t index)>;

// Forks `count` members that each run `job`; returns each one's doubles, by index.
// Throws, naming `what`, when a member fails or all have not finished within `limit`
// (those still running are killed).
std::vector<std::vector<double>> run_forked_members(std::uint32_t count, const MemberJob& job,
                                                    std::chrono::seconds limit, const std::string& what);

}  // namespace aquapool::bench::harness
