#include "client/dds/dds_entity.hpp"

#include <condition_variable>
#include <fstream>
#include <map>
#include <sstream>

#include <spdlog/spdlog.h>

#include "client/dds/dds_call.hpp"
#include "client/dds/ranked_mutex.hpp"

namespace aquapool::client::dds {

using protocol::ErrorCode;

struct Entity::Node {
  Node(dds_entity_t made, std::shared_ptr<const Node> made_in) : handle(made), parent(std::move(made_in)) {}
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  // Runs before `parent` is released, so a child is always deleted before its parent.
  ~Node() {
    // A destructor cannot throw, and the owner has let go: a failure here means
    // something deleted the entity behind its owner's back, which is a bug to name.
    if (const auto code = dds_delete(handle); code < 0) {
      spdlog::error("DDS: dds_delete of entity {} failed: {}", handle, dds_strretcode(code));
    }
  }

  const dds_entity_t handle;
  const std::shared_ptr<const Node> parent;
};

dds_entity_t Entity::get() const noexcept { return node_ ? node_->handle : 0; }

class EntityMaker {
 public:
  // The entity a create call returned, kept alive with (and deleted before) `parent`.
  static Entity made_in(const Entity& parent, dds_entity_t created, std::string_view doing, std::string_view call) {
    check(created, doing, call);
    return Entity(std::make_shared<const Entity::Node>(created, parent.node_));
  }

  static Entity participant(dds_domainid_t domain, const std::string& config_path);
};

namespace {

std::string read_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw protocol::ProtocolError(ErrorCode::InvalidArgument, "cannot read the Cyclone DDS config '" + path + "'");
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A domain is process-wide in Cyclone and deleting it deletes every participant in it,
// so the participants of a process share it, each keeping it alive. A domain's node is
// deleted under the registry's lock: a domain being deleted is still in the map (its
// weak pointer expired), and open() waits for it to go, since Cyclone refuses to create
// a domain whose id is still in use.
class DomainRegistry {
 public:
  static DomainRegistry& instance() {
    static DomainRegistry registry;
    return registry;
  }

  std::shared_ptr<const Entity::Node> open(dds_domainid_t id, const std::string& config_path) {
    std::unique_lock lock(mutex_);
    deleted_.wait(lock, [&] {
      const auto found = domains_.find(id);
      return found == domains_.end() || !found->second.expired();
    });
    if (auto shared = domains_[id].lock()) return shared;
    domains_.erase(id);  // so a config that fails below leaves no entry to wait for
    const auto config = read_config(config_path);
    const auto domain = dds_create_domain(id, config.c_str());
    check(domain, "Cyclone DDS rejected the config '" + config_path + "'", "dds_create_domain",
          ErrorCode::InvalidArgument);
    std::shared_ptr<const Entity::Node> node(new Entity::Node(domain, nullptr), [this, id](const Entity::Node* gone) {
      std::lock_guard deleting(mutex_);
      delete gone;
      domains_.erase(id);
      deleted_.notify_all();
    });
    domains_[id] = node;
    return node;
  }

 private:
  RankedMutex mutex_{LockRank::Domains};
  std::condition_variable_any deleted_;
  std::map<dds_domainid_t, std::weak_ptr<const Entity::Node>> domains_;
};

}  // namespace

Entity EntityMaker::participant(dds_domainid_t domain, const std::string& config_path) {
  auto domain_node = DomainRegistry::instance().open(domain, config_path);
  const auto created = dds_create_participant(domain, nullptr, nullptr);
  check(created, "creating the DDS participant", "dds_create_participant");
  return Entity(std::make_shared<const Entity::Node>(created, std::move(domain_node)));
}

Entity create_participant(dds_domainid_t domain, const std::string& config_path) {
  return EntityMaker::participant(domain, config_path);
}

Entity create_topic(const Entity& participant, const dds_topic_descriptor_t& type, const std::string& name,
                    const dds_qos_t* qos) {
  return EntityMaker::made_in(participant, dds_create_topic(participant.get(), &type, name.c_str(), qos, nullptr),
                              "creating the topic " + name, "dds_create_topic");
}

Entity create_writer(const Entity& topic, const dds_qos_t* qos) {
  const auto participant = check(dds_get_parent(topic.get()), "finding a topic's participant", "dds_get_parent");
  return EntityMaker::made_in(topic, dds_create_writer(participant, topic.get(), qos, nullptr), "creating a writer",
                              "dds_create_writer");
}

Entity create_reader(const Entity& topic, const dds_qos_t* qos) {
  const auto participant = check(dds_get_parent(topic.get()), "finding a topic's participant", "dds_get_parent");
  return EntityMaker::made_in(topic, dds_create_reader(participant, topic.get(), qos, nullptr), "creating a reader",
                              "dds_create_reader");
}

Entity create_builtin_reader(const Entity& participant, dds_entity_t builtin_topic) {
  return EntityMaker::made_in(participant, dds_create_reader(participant.get(), builtin_topic, nullptr, nullptr),
                              "creating a built-in topic reader", "dds_create_reader");
}

Entity create_waitset(const Entity& participant) {
  return EntityMaker::made_in(participant, dds_create_waitset(participant.get()), "creating the waitset",
                              "dds_create_waitset");
}

Entity create_guard_condition(const Entity& participant) {
  return EntityMaker::made_in(participant, dds_create_guardcondition(participant.get()),
                              "creating the guard condition", "dds_create_guardcondition");
}

void write(const Entity& writer, const void* sample, std::string_view doing) {
  check(dds_write(writer.get(), sample), doing, "dds_write", ErrorCode::Timeout);
}

dds_guid_t guid_of(const Entity& entity) {
  dds_guid_t guid{};
  check(dds_get_guid(entity.get(), &guid), "reading an entity's GUID", "dds_get_guid");
  return guid;
}

}  // namespace aquapool::client::dds
