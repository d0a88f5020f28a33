#include "client/dds/dds_waitset.hpp"

#include "client/dds/dds_call.hpp"

namespace aquapool::client::dds {

Waitset::Waitset(const Entity& participant)
    : waitset_(create_waitset(participant)), wake_(create_guard_condition(participant)) {
  check(dds_waitset_attach(waitset_.get(), wake_.get(), wake_.get()), "attaching the guard condition",
        "dds_waitset_attach");
}

void Waitset::watch(const Entity& reader) {
  check(dds_set_status_mask(reader.get(), DDS_DATA_AVAILABLE_STATUS), "watching a reader for data",
        "dds_set_status_mask");
  check(dds_waitset_attach(waitset_.get(), reader.get(), reader.get()), "watching a reader for data",
        "dds_waitset_attach");
}

void Waitset::wake() {
  check(dds_set_guardcondition(wake_.get(), true), "waking the event thread", "dds_set_guardcondition");
}

void Waitset::wait(std::chrono::milliseconds timeout) {
  // The count of triggered entities does not matter: the caller looks at every reader.
  check(dds_waitset_wait(waitset_.get(), nullptr, 0, DDS_MSECS(timeout.count())), "waiting on the waitset",
        "dds_waitset_wait");
  check(dds_set_guardcondition(wake_.get(), false), "clearing the wake", "dds_set_guardcondition");
}

}  // namespace aquapool::client::dds
