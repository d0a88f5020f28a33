#include "client/dds/dds_qos.hpp"

#include <utility>

#include "client/dds/dds_call.hpp"

namespace aquapool::client::dds {

// dds_create_qos never returns null: Cyclone aborts the process when out of memory.
Qos::Qos() : qos_(dds_create_qos()) {}

Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}

Qos::Qos(const Qos& other) : Qos() {
  check(dds_copy_qos(qos_, other.qos_), "copying a QoS", "dds_copy_qos");
}

Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}

// The dds_qset_* setters return nothing: they only store the value in the QoS, and
// Cyclone checks the policy as a whole when an entity is made with it.
Qos& Qos::reliable(std::chrono::milliseconds max_blocking) {
  dds_qset_reliability(qos_, DDS_RELIABILITY_RELIABLE, DDS_MSECS(max_blocking.count()));
  return *this;
}

Qos& Qos::durability(dds_durability_kind_t kind) {
  dds_qset_durability(qos_, kind);
  return *this;
}

Qos& Qos::keep_last(std::int32_t depth) {
  dds_qset_history(qos_, DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}

Qos& Qos::user_data(std::string_view bytes) {
  dds_qset_userdata(qos_, bytes.data(), bytes.size());
  return *this;
}

std::optional<std::string> user_data_of(const dds_qos_t& qos) {
  void* data = nullptr;
  std::size_t size = 0;
  // False when the QoS has no USER_DATA; the copy it hands out is ours to free.
  if (!dds_qget_userdata(&qos, &data, &size) || data == nullptr) return std::nullopt;
  std::string bytes(static_cast<const char*>(data), size);
  dds_free(data);
  return bytes;
}

}  // namespace aquapool::client::dds
