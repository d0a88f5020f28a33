#pragma once
// Takes everything a Cyclone DDS reader holds, in batches, handing each sample and
// its info to `each` (invalid samples too: they carry the key and the instance state
// of an instance whose writers left). Used on the event thread of a DdsTransport.

#include <array>
#include <cstddef>

#include <dds/dds.h>

namespace aquapool::client::dds {

template <typename Sample, typename Each>
void take_samples(dds_entity_t reader, Each&& each) {
  constexpr std::size_t kBatch = 256;
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  for (;;) {
    samples[0] = nullptr;
    const dds_return_t taken = dds_take(reader, samples.data(), infos.data(), kBatch, kBatch);
    if (taken <= 0) return;
    for (std::size_t i = 0; i < static_cast<std::size_t>(taken); ++i) {
      each(*static_cast<const Sample*>(samples[i]), infos[i]);
    }
    dds_return_loan(reader, samples.data(), taken);
    if (static_cast<std::size_t>(taken) < kBatch) return;
  }
}

}  // namespace aquapool::client::dds
