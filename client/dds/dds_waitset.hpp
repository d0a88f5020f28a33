#pragma once
// A Cyclone DDS waitset with its own guard condition: an event thread waits on it for
// data on the readers it watches, for wake(), or for a timeout. Owns both entities
// (client/dds/dds_entity.hpp); Cyclone stops watching a reader when it is deleted.
//
// wait() is for one thread (the event thread); watch() and wake() may be
// called from any thread. A wake() that comes while no one waits makes the next wait()
// return at once, so a change made before wake() is never slept through.

#include <chrono>

#include "client/dds/dds_entity.hpp"

namespace aquapool::client::dds {

class Waitset {
 public:
  explicit Waitset(const Entity& participant);

  // Wakes wait() whenever `reader` has data.
  void watch(const Entity& reader);
  void wake();
  // Returns when a watched reader has data, wake() was called, or `timeout` passed;
  // clears the wake, so the next wait() sleeps until the next one.
  void wait(std::chrono::milliseconds timeout);

 private:
  Entity waitset_;
  Entity wake_;
};

}  // namespace aquapool::client::dds
