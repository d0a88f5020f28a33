#pragma once
// Owned Cyclone DDS entities and the calls that make and use them; with
// client/dds/dds_qos.hpp, dds_waitset.hpp and take_samples.hpp, the only code of
// client/dds that calls the C API. Every call's return code is checked
// (client/dds/dds_call.hpp): creating an entity fails with Internal, writing with
// Timeout, opening a domain with InvalidArgument.
//
// An Entity is deleted (dds_delete) exactly once: when its owner lets it go — the
// destructor, reset(), or moving another over it — and nothing made in it is left.
// Cyclone deletes an entity's children with it, so every entity keeps the one it was
// made in alive: a reader or writer its topic, a topic, waitset or guard condition its
// participant, a participant its domain. Whatever order owners let go in, children go
// first, and no handle is ever used or deleted after Cyclone deleted it. A thread
// still using an entity when its owner closes (a barrier writing its arrival while
// the transport closes) so delays that delete until it is done. This is how
// cyclonedds-cxx's reference types hold their parents.
//
// Move-only: one owner per Entity. Its parent is shared with its children through
// std::shared_ptr, so owners on different threads may let go at the same time.

#include <memory>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace aquapool::client::dds {

class Entity {
 public:
  Entity() = default;  // owns nothing; get() is 0
  Entity(Entity&&) noexcept = default;
  Entity& operator=(Entity&&) noexcept = default;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  ~Entity() = default;

  // The handle for a C call; valid as long as this Entity owns it.
  dds_entity_t get() const noexcept;
  explicit operator bool() const noexcept { return node_ != nullptr; }
  // Lets go now, as the destructor would.
  void reset() noexcept { node_.reset(); }

  // The handle and its parent, shared with children; defined in dds_entity.cpp.
  struct Node;

 private:
  friend class EntityMaker;  // the one maker of Entities, in dds_entity.cpp
  explicit Entity(std::shared_ptr<const Node> node) noexcept : node_(std::move(node)) {}

  std::shared_ptr<const Node> node_;
};

// A participant in domain `domain`. The domain is process-wide in Cyclone and shared by
// every participant of this process in it: the first one opens it with the Cyclone
// XML at `config_path` (later ones do not read theirs), the last one's delete deletes
// it. Throws InvalidArgument when the XML cannot be read or Cyclone rejects it.
Entity create_participant(dds_domainid_t domain, const std::string& config_path);

Entity create_topic(const Entity& participant, const dds_topic_descriptor_t& type, const std::string& name,
                    const dds_qos_t* qos);
// A writer or reader in the topic's participant.
Entity create_writer(const Entity& topic, const dds_qos_t* qos);
Entity create_reader(const Entity& topic, const dds_qos_t* qos);
// A reader of a built-in topic such as DDS_BUILTIN_TOPIC_DCPSPUBLICATION, with its
// default QoS.
Entity create_builtin_reader(const Entity& participant, dds_entity_t builtin_topic);
Entity create_waitset(const Entity& participant);
Entity create_guard_condition(const Entity& participant);

// Writes one sample of the writer's topic type; `doing` names it in the error
// ("writing a heartbeat"). Throws Timeout when Cyclone fails it: a reliable write
// that found no room within the QoS's max blocking time, or a writer refused.
void write(const Entity& writer, const void* sample, std::string_view doing);

dds_guid_t guid_of(const Entity& entity);

}  // namespace aquapool::client::dds
