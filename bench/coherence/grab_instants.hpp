#pragma once
// When the coherence bench's grabber samples the displays. A grabber on a fixed grid
// shares its phase with the commits and the nodes' frames for a whole run, so a run
// measures one or two phases and is all or nothing; the paper's frame grabber ran on
// a clock of its own. Stratified instants — one uniformly random instant inside each
// slot — keep the grab rate and make a run estimate the fraction of time the
// displays disagree, whatever the phases.

#include <cstdint>
#include <vector>

namespace aquapool::bench::coherence {

// `count` instants from `start_ns`, the k-th uniformly within [start + k·slot,
// start + (k+1)·slot), from `seed` (the same seed gives the same instants).
std::vector<std::int64_t> stratified_instants(std::int64_t start_ns, std::int64_t slot_ns, std::uint32_t count,
                                              std::uint64_t seed);

// What docs/SYNC.md's model predicts for free mode: nodes at one frame period F
// whose frames are offset by `phases_ns` (each node's against the first; the first's
// own is 0) disagree after every update from the first node showing it to the last:
// over an update period P that is the mean, over where in a frame the update lands,
// of the spread of the nodes' next frames, divided by P. Returns a fraction (0…1).
double free_mode_expected(const std::vector<double>& phases_ns, double frame_ns, double update_ns);

}  // namespace aquapool::bench::coherence
