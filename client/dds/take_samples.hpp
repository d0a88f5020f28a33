#pragma once
// Takes everything a Cyclone DDS reader holds, in batches, handing each sample and
// its info to `each` (invalid samples too: they carry the key and the instance state
// of an instance whose writers left). Used on the event thread of a DdsTransport.
// Throws (client/dds/dds_call.hpp) when Cyclone fails the take or the return of its
// loan; `each` runs while the batch is on loan, so it must not keep the sample.

#include <array>
#include <cstddef>

#include <dds/dds.h>

#include "client/dds/dds_call.hpp"
#include "client/dds/dds_entity.hpp"

namespace aquapool::client::dds {

template <typename Sample, typename Each>
void take_samples(const Entity& reader, Each&& each) {
  constexpr std::size_t kBatch = 256;
  std::array<void*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  for (;;) {
    samples[0] = nullptr;  // asks Cyclone to lend its own buffers
    const auto taken = static_cast<std::size_t>(
        check(dds_take(reader.get(), samples.data(), infos.data(), kBatch, kBatch), "taking samples", "dds_take"));
    if (taken == 0) return;
    try {
      for (std::size_t i = 0; i < taken; ++i) each(*static_cast<const Sample*>(samples[i]), infos[i]);
    } catch (...) {
      // Unchecked: the error on its way out says more than a failed return would.
      dds_return_loan(reader.get(), samples.data(), static_cast<int32_t>(taken));
      throw;
    }
    check(dds_return_loan(reader.get(), samples.data(), static_cast<int32_t>(taken)), "returning taken samples",
          "dds_return_loan");
    if (taken < kBatch) return;
  }
}

}  // namespace aquapool::client::dds
