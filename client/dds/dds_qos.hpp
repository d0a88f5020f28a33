#pragma once
// An owned Cyclone DDS QoS (dds_qos_t): made with the object, deleted with it, so no
// path between building a policy and handing it to Cyclone can leak it. Setters
// return the Qos, so a policy reads as one statement:
//
//   Qos qos;
//   qos.reliable(timeout).durability(DDS_DURABILITY_TRANSIENT_LOCAL).keep_last(4);
//
// A copy is a deep copy (a writer's QoS is its topic's plus credentials). Cyclone only
// reads a QoS it is given, so one Qos may serve many creations; not thread-safe.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace aquapool::client::dds {

class Qos {
 public:
  Qos();
  ~Qos();
  Qos(const Qos& other);
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&&) = delete;

  // RELIABLE; a write blocks at most `max_blocking` for room in the writer's history.
  Qos& reliable(std::chrono::milliseconds max_blocking);
  Qos& durability(dds_durability_kind_t kind);
  Qos& keep_last(std::int32_t depth);
  // USER_DATA: what every matching participant sees of this writer (its credentials).
  Qos& user_data(std::string_view bytes);

  const dds_qos_t* get() const noexcept { return qos_; }

 private:
  dds_qos_t* qos_;
};

// The USER_DATA of a QoS that Cyclone owns (a discovered endpoint's), if it has any.
std::optional<std::string> user_data_of(const dds_qos_t& qos);

}  // namespace aquapool::client::dds
