#include "client/dds/dds_transport.hpp"

#include <array>
#include <atomic>
#include <condition_variable>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include <dds/dds.h>
#include <spdlog/spdlog.h>

#include "client/dds/commit_assembler.hpp"
#include "client/dds/sync_channels.hpp"
#include "client/dds/take_samples.hpp"
#include "client/dds/writer_credentials.hpp"
#include "client/dds/writer_rights.hpp"
#include "pool_topics.h"
#include "pools/elements.hpp"
#include "pools/pool.hpp"
#include "protocol/access_rights.hpp"
#include "protocol/steady_clock.hpp"

namespace aquapool::client {

using protocol::ErrorCode;
using protocol::ProtocolError;

namespace {

std::string dds_error(const char* what, dds_return_t code) {
  return std::string(what) + ": " + dds_strretcode(code);
}

dds_entity_t checked(dds_entity_t entity, const char* what) {
  if (entity < 0) throw ProtocolError(ErrorCode::Internal, dds_error(what, entity));
  return entity;
}

// Every topic has the same QoS on both sides, so writers and readers always match.
dds_qos_t* pool_qos(const TransportOptions& options) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(options.request_timeout.count()));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, static_cast<int32_t>(options.dds_history_depth));
  return qos;
}

std::uint64_t random_epoch() {
  std::random_device device;
  return (std::uint64_t{device()} << 32) | device();
}

std::string read_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ProtocolError(ErrorCode::InvalidArgument, "cannot read the Cyclone DDS config '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The samples of the pool topics that their writer's rights let through
// (client/dds/writer_rights.hpp); `allowed` is asked with the sample and its info.
template <typename Sample, typename Allowed, typename Each>
void take_allowed(dds_entity_t reader, Allowed&& allowed, Each&& each) {
  dds::take_samples<Sample>(reader, [&](const Sample& sample, const dds_sample_info_t& info) {
    if (info.valid_data && allowed(sample, info)) each(sample);
  });
}

}  // namespace

std::string default_dds_config_path() { return AQUAPOOL_DDS_SOURCE_CONFIG; }

namespace {

// A domain is process-wide in Cyclone DDS and deleting it deletes every participant
// in it, so transports of one process share it and the last one out deletes it.
class DomainRegistry {
 public:
  static DomainRegistry& instance() {
    static DomainRegistry registry;
    return registry;
  }

  void acquire(dds_domainid_t id, const std::string& config_path) {
    std::lock_guard lock(mutex_);
    auto& entry = domains_[id];
    if (entry.users++ > 0) return;
    const auto config = read_config(config_path);
    entry.entity = dds_create_domain(id, config.c_str());
    if (entry.entity < 0) {
      const auto code = entry.entity;
      domains_.erase(id);
      throw ProtocolError(ErrorCode::InvalidArgument,
                          dds_error(("Cyclone DDS rejected the config '" + config_path + "'").c_str(), code));
    }
  }

  void release(dds_domainid_t id) {
    std::lock_guard lock(mutex_);
    const auto found = domains_.find(id);
    if (found == domains_.end() || --found->second.users > 0) return;
    dds_delete(found->second.entity);
    domains_.erase(found);
  }

 private:
  struct Domain {
    dds_entity_t entity = 0;
    int users = 0;
  };
  std::mutex mutex_;
  std::map<dds_domainid_t, Domain> domains_;
};

}  // namespace

// One subscription: its own readers (so TRANSIENT_LOCAL replays the pool's current
// state to it alone) and the assembler that turns their samples into commits.
struct DdsSubscription {
  protocol::PoolInfo shape;
  SubscriptionHandlers handlers;
  dds_entity_t element_reader = 0;
  dds_entity_t marker_reader = 0;
  std::optional<dds::CommitAssembler> assembler;
  std::optional<std::uint64_t> writer_epoch;  // of the markers these readers took
  bool snapshot_delivered = false;
};

// What the event thread hands to handlers once the lock is released.
struct Delivery {
  std::shared_ptr<DdsSubscription> subscription;
  dds::AssembledCommits commits;
};

class DdsTransport::Participant {
 public:
  explicit Participant(TransportOptions options)
      : options_(std::move(options)),
        rights_table_(protocol::AccessRights::defaults()) {}
  ~Participant() { close(); }

  void connect() {
    std::lock_guard lock(mutex_);
    if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is closed");
    if (participant_ > 0) return;
    // As the server's handshake: an unknown role fails authentication.
    if (rights_table_.find(options_.role) == nullptr) {
      throw ProtocolError(ErrorCode::AuthFailed, "role '" + options_.role + "' is not known (DDS roles: node, writer, admin)");
    }
    const auto config_path = options_.dds_config.empty() ? default_dds_config_path() : options_.dds_config;
    domain_id_ = static_cast<dds_domainid_t>(options_.dds_domain);
    DomainRegistry::instance().acquire(domain_id_, config_path);
    holds_domain_ = true;
    participant_ = checked(dds_create_participant(domain_id_, nullptr, nullptr), "creating the DDS participant");
    writer_rights_.emplace(participant_, options_.token, rights_table_);
    dds_guid_t guid{};
    dds_get_guid(participant_, &guid);
    dds::ParticipantGuid participant_guid{};
    std::copy(std::begin(guid.v), std::end(guid.v), participant_guid.begin());
    member_ = dds::guid_hex(participant_guid);
    credentials_ = dds::writer_credentials(options_.token, participant_guid, options_.client_name, options_.role);
    dds_qos_t* qos = pool_qos(options_);
    dds_qos_t* writer_qos = writer_qos_with_credentials();
    shape_topic_ = checked(dds_create_topic(participant_, &aquapool_dds_PoolShape_desc, "aquapool_pool_shape", qos, nullptr),
                           "creating the pool shape topic");
    marker_topic_ = checked(dds_create_topic(participant_, &aquapool_dds_CommitMarker_desc, "aquapool_commit_marker", qos, nullptr),
                            "creating the commit marker topic");
    for (const auto kind : {protocol::PoolKind::Projector, protocol::PoolKind::Pipe, protocol::PoolKind::Sensor,
                            protocol::PoolKind::Data}) {
      const auto name = "aquapool_" + std::string(pools::kind_name(kind)) + "_element";
      element_topics_[kind] =
          checked(dds_create_topic(participant_, &aquapool_dds_ElementSample_desc, name.c_str(), qos, nullptr),
                  "creating an element topic");
    }
    // The pool writers open with the first allocate or write (writer_of): a process
    // that only reads publishes nothing on the pool topics, which DDS Security's
    // permissions can then forbid it (deploy/dds-security/).
    dds_delete_qos(qos);
    waitset_ = checked(dds_create_waitset(participant_), "creating the waitset");
    wake_ = checked(dds_create_guardcondition(participant_), "creating the guard condition");
    dds_waitset_attach(waitset_, wake_, wake_);
    sync_ = std::make_shared<dds::SyncChannels>(participant_, waitset_, writer_qos, member_, options_.request_timeout,
                                                *writer_rights_, [this](const std::string& reference) {
                                                  reference_changed(reference);
                                                });
    dds_delete_qos(writer_qos);
    event_thread_ = std::thread([this] { event_loop(); });
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      if (closed_) return;
      closed_ = true;
      if (wake_ > 0) dds_set_guardcondition(wake_, true);
    }
    if (sync_) sync_->close();
    snapshot_cv_.notify_all();
    if (event_thread_.joinable()) event_thread_.join();
    std::lock_guard lock(mutex_);
    subscriptions_.clear();
    sync_.reset();
    // Deleting the participant deletes every reader, writer, topic and condition in it.
    if (participant_ > 0) dds_delete(participant_);
    participant_ = 0;
    if (holds_domain_) DomainRegistry::instance().release(domain_id_);
    holds_domain_ = false;
  }

  bool connected() const {
    std::lock_guard lock(mutex_);
    return participant_ > 0 && !closed_;
  }

  void set_connection_handler(std::function<void(const ConnectionEvent&)> handler) {
    std::lock_guard lock(mutex_);
    connection_handler_ = std::move(handler);
  }

  protocol::PoolInfo allocate(const protocol::Allocate& request) {
    std::optional<protocol::Error> error;
    const auto size = pools::resolve_element_size(request.kind, request.element_size, request.element_count, {}, error);
    if (error) throw ProtocolError(error->code, error->message);
    if (request.name.empty()) throw ProtocolError(ErrorCode::InvalidArgument, "a pool needs a name");
    if (!own_rights().can_allocate(request.name)) {
      throw ProtocolError(ErrorCode::PermissionDenied,
                          "role '" + options_.role + "' may not allocate pool '" + request.name + "'");
    }
    // Opened before the discovery wait, so readers have matched them by the first write.
    const auto shape_writer = writer_of(shape_topic_, "aquapool_pool_shape");
    writer_of(marker_topic_, "aquapool_commit_marker");
    writer_of(element_topics_.at(request.kind), "the element topic");
    // Without a server, "allocate an existing pool" means: whoever already publishes
    // its shape within the discovery wait owns it, and this is an attach.
    if (const auto existing = find_published(request.name, options_.dds_discovery_wait)) {
      if (existing->kind != request.kind || existing->element_size != size ||
          existing->element_count != request.element_count) {
        // The code and wording of aquapoold's refusal (server/pool_registry.cpp).
        throw ProtocolError(ErrorCode::PoolExists,
                            "pool '" + request.name + "' exists as " + std::to_string(existing->element_count) + " " +
                                std::string(pools::kind_name(existing->kind)) + " elements of " +
                                std::to_string(existing->element_size) + " bytes, not " +
                                std::to_string(request.element_count) + " " +
                                std::string(pools::kind_name(request.kind)) + " elements of " + std::to_string(size) +
                                " bytes");
      }
      return remember(*existing, Role::Reader);
    }
    protocol::PoolInfo info{0, request.name, request.kind, size, request.element_count, 0};
    const auto remembered = remember(info, Role::Writer);
    aquapool_dds_PoolShape shape{};
    shape.pool = const_cast<char*>(request.name.c_str());
    shape.kind = static_cast<uint8_t>(request.kind);
    shape.element_size = size;
    shape.element_count = request.element_count;
    check_write(dds_write(shape_writer, &shape), "publishing the pool shape");
    write_marker(request.name, 0, protocol::steady_now_ns(), 0, {}, {});
    return remembered;
  }

  protocol::PoolInfo attach(const std::string& pool) {
    if (!own_rights().can_read(pool)) {
      throw ProtocolError(ErrorCode::PermissionDenied, "role '" + options_.role + "' may not read pool '" + pool + "'");
    }
    if (const auto known = local_info(pool)) return *known;
    const auto found = find_published(pool, options_.request_timeout);
    if (!found) {
      throw ProtocolError(ErrorCode::UnknownPool, "no pool named '" + pool + "' is published in DDS domain " +
                                                      std::to_string(options_.dds_domain) + " (waited " +
                                                      std::to_string(options_.request_timeout.count()) + " ms)");
    }
    return remember(*found, Role::Reader);
  }

  std::vector<protocol::PoolInfo> list_pools() {
    std::vector<protocol::PoolInfo> pools;
    for (const auto& [name, info] : published(options_.dds_discovery_wait, {})) pools.push_back(info);
    return pools;
  }

  void subscribe(const std::string& pool, SubscriptionHandlers handlers) {
    const auto shape = attach(pool);
    auto subscription = std::make_shared<DdsSubscription>();
    subscription->shape = shape;
    subscription->handlers = std::move(handlers);
    std::unique_lock lock(mutex_);
    if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is closed");
    if (subscriptions_.contains(pool)) {
      throw ProtocolError(ErrorCode::InvalidArgument, "already subscribed to pool '" + pool + "'");
    }
    open_readers(*subscription);
    subscriptions_[pool] = subscription;
    dds_set_guardcondition(wake_, true);
    const bool whole = snapshot_cv_.wait_for(lock, options_.request_timeout,
                                             [&] { return closed_ || subscription->snapshot_delivered; });
    if (whole && subscription->snapshot_delivered) return;
    close_readers(*subscription);
    subscriptions_.erase(pool);
    if (closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport closed while subscribing");
    throw ProtocolError(ErrorCode::Timeout, "no whole commit of pool '" + pool + "' arrived within " +
                                                std::to_string(options_.request_timeout.count()) +
                                                " ms (is its writer running?)");
  }

  std::optional<protocol::BarrierRelease> barrier(const protocol::BarrierArrive& arrive,
                                                  std::chrono::milliseconds timeout) {
    return sync()->barrier(arrive, timeout);
  }

  ClockSample clock_ping() { return sync()->clock_ping(); }

  std::string member() const {
    std::lock_guard lock(mutex_);
    return member_;
  }

  std::string clock_reference() const { return sync()->reference(); }

  void unsubscribe(const std::string& pool) {
    std::lock_guard lock(mutex_);
    const auto found = subscriptions_.find(pool);
    if (found == subscriptions_.end()) return;
    close_readers(*found->second);
    subscriptions_.erase(found);
  }

  protocol::WriteAck write(const std::string& pool, std::int64_t present_at_ns,
                           std::vector<protocol::ElementRange> ranges) {
    if (!connected()) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is not connected");
    // Not mutex_: a reliable write may block on a slow reader, and the event thread
    // must keep draining this process's own readers meanwhile.
    std::unique_lock lock(write_mutex_);
    const auto found = written_.find(pool);
    if (found == written_.end()) {
      lock.unlock();  // local_info takes mutex_, which remember() holds before write_mutex_
      if (local_info(pool)) {
        throw ProtocolError(ErrorCode::PermissionDenied,
                            "pool '" + pool + "' was allocated by another participant, which writes it; over DDS "
                            "a pool has one writer, since two would number the same versions (docs/DDS.md)");
      }
      throw ProtocolError(ErrorCode::UnknownPool, "pool '" + pool + "' is not allocated or attached here");
    }
    if (!own_rights().can_write(pool)) {
      throw ProtocolError(ErrorCode::PermissionDenied, "role '" + options_.role + "' may not write pool '" + pool + "'");
    }
    auto& state = found->second;
    const auto commit_time = protocol::steady_now_ns();
    const auto version = state.commit(ranges, commit_time, present_at_ns);  // validates the whole batch first
    std::vector<std::uint32_t> changed;
    protocol::Bytes values;
    const auto element_writer = writer_of(element_topics_.at(state.info().kind), "the element topic");
    aquapool_dds_ElementSample sample{};
    sample.pool = const_cast<char*>(pool.c_str());
    sample.version = version;
    for (const auto& range : ranges) {
      for (std::uint32_t i = 0; i < range.count; ++i) {
        sample.index = range.first + i;
        sample.bytes._buffer = reinterpret_cast<uint8_t*>(const_cast<std::byte*>(range.bytes.data())) +
                               std::size_t{i} * state.element_size();
        sample.bytes._length = state.element_size();
        sample.bytes._maximum = state.element_size();
        sample.bytes._release = false;
        check_write(dds_write(element_writer, &sample), "writing an element");
        changed.push_back(sample.index);
      }
      values.insert(values.end(), range.bytes.begin(), range.bytes.end());
    }
    write_marker(pool, version, commit_time, present_at_ns, changed, values);
    return {state.info().pool_id, version, commit_time};
  }

 private:
  TransportOptions options_;
  // The server's default roles: the DDS transport has no server config to read others from.
  protocol::AccessRights rights_table_;
  std::optional<dds::WriterRights> writer_rights_;  // from connect(): it reads the participant's discovery
  std::string member_;  // this participant's GUID in hex
  const std::uint64_t epoch_ = random_epoch();  // this run's, in every marker it writes
  std::shared_ptr<dds::SyncChannels> sync_;  // shared: a barrier() may still be waking up as close() ends
  mutable std::mutex mutex_;
  std::condition_variable snapshot_cv_;
  bool closed_ = false;
  dds_domainid_t domain_id_ = 0;
  bool holds_domain_ = false;
  dds_entity_t participant_ = 0;
  dds_entity_t shape_topic_ = 0;
  dds_entity_t marker_topic_ = 0;
  std::map<protocol::PoolKind, dds_entity_t> element_topics_;
  std::string credentials_;  // USER_DATA of every writer (client/dds/writer_credentials.hpp)
  std::mutex writers_mutex_;
  std::map<dds_entity_t, dds_entity_t> writers_;  // topic → this participant's writer
  dds_entity_t waitset_ = 0;
  dds_entity_t wake_ = 0;
  std::thread event_thread_;
  std::function<void(const ConnectionEvent&)> connection_handler_;
  std::map<std::string, protocol::PoolInfo> known_;  // attached or allocated here, by name
  std::mutex write_mutex_;                          // guards written_ and the writes themselves
  std::map<std::string, pools::Pool> written_;       // this process's view as a writer
  std::map<std::string, std::shared_ptr<DdsSubscription>> subscriptions_;

  // connect() refused roles that do not exist.
  std::shared_ptr<dds::SyncChannels> sync() const {
    std::lock_guard lock(mutex_);
    if (closed_ || !sync_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is not connected");
    return sync_;
  }

  const protocol::RoleRights& own_rights() const { return *rights_table_.find(options_.role); }

  // credentials_ is set once, in connect(), before any writer opens.
  dds_qos_t* writer_qos_with_credentials() const {
    dds_qos_t* qos = pool_qos(options_);
    dds_qset_userdata(qos, credentials_.data(), credentials_.size());
    return qos;
  }

  dds_entity_t writer_of(dds_entity_t topic, const char* topic_name) {
    std::lock_guard lock(writers_mutex_);
    if (const auto found = writers_.find(topic); found != writers_.end()) return found->second;
    dds_qos_t* qos = writer_qos_with_credentials();
    const auto writer = dds_create_writer(participant_, topic, qos, nullptr);
    dds_delete_qos(qos);
    if (writer == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) {
      throw ProtocolError(ErrorCode::PermissionDenied,
                          std::string("DDS Security's permissions do not let this participant publish ") + topic_name);
    }
    return writers_.emplace(topic, checked(writer, "creating a writer")).first->second;
  }

  static void check_write(dds_return_t code, const char* what) {
    if (code < 0) throw ProtocolError(ErrorCode::Timeout, dds_error(what, code));
  }

  void write_marker(const std::string& pool, std::uint64_t version, std::int64_t commit_time_ns,
                    std::int64_t present_at_ns, std::vector<std::uint32_t> elements, protocol::Bytes values) {
    aquapool_dds_CommitMarker marker{};
    marker.pool = const_cast<char*>(pool.c_str());
    marker.version = version;
    marker.epoch = epoch_;
    marker.commit_time_ns = commit_time_ns;
    marker.present_at_ns = present_at_ns;
    marker.elements._buffer = elements.data();
    marker.elements._length = static_cast<uint32_t>(elements.size());
    marker.elements._maximum = marker.elements._length;
    marker.elements._release = false;
    marker.values._buffer = reinterpret_cast<uint8_t*>(values.data());
    marker.values._length = static_cast<uint32_t>(values.size());
    marker.values._maximum = marker.values._length;
    marker.values._release = false;
    check_write(dds_write(writer_of(marker_topic_, "aquapool_commit_marker"), &marker), "writing a commit marker");
  }

  std::optional<protocol::PoolInfo> local_info(const std::string& pool) const {
    std::lock_guard lock(mutex_);
    const auto found = known_.find(pool);
    if (found == known_.end()) return std::nullopt;
    return found->second;
  }

  // Over DDS the participant that published a pool's shape is its one writer: nothing
  // serialises two writers' versions as aquapoold does.
  enum class Role { Reader, Writer };

  // Gives the pool this transport's id, and the writer its view of the pool.
  protocol::PoolInfo remember(protocol::PoolInfo info, Role role) {
    std::lock_guard lock(mutex_);
    if (const auto found = known_.find(info.name); found != known_.end()) return found->second;
    info.pool_id = static_cast<std::uint32_t>(known_.size() + 1);
    known_.emplace(info.name, info);
    if (role == Role::Reader) return info;
    std::lock_guard write_lock(write_mutex_);
    written_.emplace(info.name, pools::Pool(info, 0, 0, protocol::Bytes(std::size_t{info.element_size} * info.element_count),
                                            std::vector<std::uint64_t>(info.element_count, 0)));
    return info;
  }

  // The shapes (and newest versions) of the pools published in the domain, waiting at
  // most `wait` and returning early once `wanted` is seen.
  std::map<std::string, protocol::PoolInfo> published(std::chrono::milliseconds wait,
                                                      const std::optional<std::string>& wanted) {
    dds_entity_t shape_reader = 0;
    dds_entity_t marker_reader = 0;
    {
      std::lock_guard lock(mutex_);
      if (closed_ || participant_ <= 0) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is not connected");
      dds_qos_t* qos = pool_qos(options_);
      shape_reader = checked(dds_create_reader(participant_, shape_topic_, qos, nullptr), "creating a shape reader");
      marker_reader = checked(dds_create_reader(participant_, marker_topic_, qos, nullptr), "creating a marker reader");
      dds_delete_qos(qos);
    }
    std::map<std::string, protocol::PoolInfo> shapes;
    std::map<std::string, std::uint64_t> versions;
    const auto deadline = std::chrono::steady_clock::now() + wait;
    for (;;) {
      take_allowed<aquapool_dds_PoolShape>(
          shape_reader,
          [&](const aquapool_dds_PoolShape& shape, const dds_sample_info_t& info) {
            return writer_rights_->may_allocate(info.publication_handle, shape.pool);
          },
          [&](const aquapool_dds_PoolShape& shape) {
        const auto kind = static_cast<protocol::PoolKind>(shape.kind);
        if (shape.kind < 1 || shape.kind > 4) {
          spdlog::warn("DDS: ignoring pool '{}' with unknown kind {}", shape.pool, shape.kind);
          return;
        }
        shapes[shape.pool] = {0, shape.pool, kind, shape.element_size, shape.element_count, 0};
      });
      take_allowed<aquapool_dds_CommitMarker>(
          marker_reader,
          [&](const aquapool_dds_CommitMarker& marker, const dds_sample_info_t& info) {
            return writer_rights_->may_write(info.publication_handle, marker.pool);
          },
          [&](const aquapool_dds_CommitMarker& marker) {
        auto& newest = versions[marker.pool];
        newest = std::max<std::uint64_t>(newest, marker.version);
      });
      const bool seen = wanted && shapes.contains(*wanted) && versions.contains(*wanted);
      if (seen || std::chrono::steady_clock::now() >= deadline) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    dds_delete(shape_reader);
    dds_delete(marker_reader);
    for (auto& [name, info] : shapes) {
      if (const auto found = versions.find(name); found != versions.end()) info.version = found->second;
    }
    return shapes;
  }

  std::optional<protocol::PoolInfo> find_published(const std::string& pool, std::chrono::milliseconds wait) {
    auto shapes = published(wait, pool);
    const auto found = shapes.find(pool);
    if (found == shapes.end()) return std::nullopt;
    return found->second;
  }

  // Caller holds mutex_.
  void open_readers(DdsSubscription& subscription) {
    dds_qos_t* qos = pool_qos(options_);
    // A reader keeps more than the writer's durable depth so that a burst between two
    // takes does not overwrite samples the assembler still needs.
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, static_cast<int32_t>(options_.dds_history_depth * 64));
    subscription.element_reader =
        checked(dds_create_reader(participant_, element_topics_.at(subscription.shape.kind), qos, nullptr),
                "creating an element reader");
    subscription.marker_reader =
        checked(dds_create_reader(participant_, marker_topic_, qos, nullptr), "creating a marker reader");
    dds_delete_qos(qos);
    for (const auto reader : {subscription.element_reader, subscription.marker_reader}) {
      dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
      dds_waitset_attach(waitset_, reader, reader);
    }
    subscription.assembler.emplace(subscription.shape);
  }

  void close_readers(DdsSubscription& subscription) {
    close_reader(subscription.element_reader);
    close_reader(subscription.marker_reader);
  }

  void close_reader(dds_entity_t& reader) {
    if (reader == 0) return;
    dds_waitset_detach(waitset_, reader);
    dds_delete(reader);
    reader = 0;
  }

  // Caller holds mutex_. Feeds one subscription's new samples to its assembler.
  Delivery collect(const std::shared_ptr<DdsSubscription>& subscription) {
    auto& assembler = *subscription->assembler;
    const auto& name = subscription->shape.name;
    // Another pool's samples are skipped silently; a writer not allowed to write this
    // one is named once (client/dds/writer_rights.hpp).
    const auto from_writer_of = [&](dds_entity_t reader) {
      return [&, reader](const auto& sample, const dds_sample_info_t& info) {
        return name == sample.pool && writer_rights_->may_write(info.publication_handle, name);
      };
    };
    // Zero once the first snapshot is built (below).
    if (subscription->element_reader != 0) take_allowed<aquapool_dds_ElementSample>(
        subscription->element_reader, from_writer_of(subscription->element_reader),
        [&](const aquapool_dds_ElementSample& sample) {
          dds::ElementArrival element{sample.index, sample.version, {}};
          const auto* bytes = reinterpret_cast<const std::byte*>(sample.bytes._buffer);
          element.bytes.assign(bytes, bytes + sample.bytes._length);
          if (!assembler.add_element(std::move(element))) {
            spdlog::warn("DDS: pool '{}': dropped element {} of {} bytes (does not fit the pool)", name, sample.index,
                         sample.bytes._length);
          }
        });
    bool writer_restarted = false;
    take_allowed<aquapool_dds_CommitMarker>(
        subscription->marker_reader, from_writer_of(subscription->marker_reader),
        [&](const aquapool_dds_CommitMarker& sample) {
          if (!subscription->writer_epoch) subscription->writer_epoch = sample.epoch;
          if (sample.epoch != *subscription->writer_epoch) writer_restarted = true;
          if (writer_restarted) return;
          const auto* values = reinterpret_cast<const std::byte*>(sample.values._buffer);
          dds::MarkerArrival marker{sample.version, sample.commit_time_ns, sample.present_at_ns,
                                    {sample.elements._buffer, sample.elements._buffer + sample.elements._length},
                                    {values, values + sample.values._length}};
          if (!assembler.add_marker(std::move(marker))) {
            spdlog::warn("DDS: pool '{}': dropped commit marker {} (names elements outside the pool, or its "
                         "bytes do not match them)", name, sample.version);
          }
        });
    Delivery delivery{subscription, assembler.drain()};
    if (writer_restarted || delivery.commits.lost) {
      spdlog::warn("DDS: pool '{}': {}; reading the pool afresh", name,
                   writer_restarted ? "its writer restarted (a new epoch numbers versions from 0 again)"
                                    : "samples were lost before they were taken");
      close_readers(*subscription);
      open_readers(*subscription);
      subscription->writer_epoch.reset();
    } else if (assembler.has_snapshot()) {
      // Markers carry every later commit whole: the element samples, sent to every
      // element reader, would only double each commit's traffic.
      close_reader(subscription->element_reader);
    }
    return delivery;
  }

  void event_loop() {
    {
      std::function<void(const ConnectionEvent&)> handler;
      {
        std::lock_guard lock(mutex_);
        handler = connection_handler_;
      }
      if (handler) {
        handler({ConnectionState::Connected, "DDS domain " + std::to_string(options_.dds_domain), false});
      }
    }
    for (;;) {
      dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(dds::SyncChannels::kHeartbeatEvery.count()));
      std::vector<Delivery> deliveries;
      {
        std::lock_guard lock(mutex_);
        if (closed_) return;
        dds_set_guardcondition(wake_, false);
        for (const auto& [name, subscription] : subscriptions_) deliveries.push_back(collect(subscription));
      }
      for (auto& delivery : deliveries) deliver(delivery);
      sync_->poll();
    }
  }

  // Samples of the old time base must not mix with the new one's: the same event as
  // after a reconnect to another server makes Client start its clock estimate afresh.
  void reference_changed(const std::string& reference) {
    std::function<void(const ConnectionEvent&)> handler;
    {
      std::lock_guard lock(mutex_);
      handler = connection_handler_;
    }
    if (handler) handler({ConnectionState::Connected, "DDS clock reference is now participant " + reference, true});
  }

  // Runs handlers without the lock, so they may call non-blocking methods.
  void deliver(Delivery& delivery) {
    auto& subscription = *delivery.subscription;
    if (delivery.commits.snapshot) {
      const bool first = !subscription.snapshot_delivered;
      if (subscription.handlers.on_snapshot) {
        // Every snapshot after the first follows a re-read, as one after a reconnect does.
        subscription.handlers.on_snapshot(*delivery.commits.snapshot, !first);
      }
      if (first) {
        std::lock_guard lock(mutex_);
        subscription.snapshot_delivered = true;
        snapshot_cv_.notify_all();
      }
    }
    if (delivery.commits.update && subscription.handlers.on_update) {
      subscription.handlers.on_update(*delivery.commits.update);
    }
  }
};

DdsTransport::DdsTransport(TransportOptions options) : participant_(std::make_unique<Participant>(std::move(options))) {}
DdsTransport::~DdsTransport() = default;

void DdsTransport::connect() { participant_->connect(); }
void DdsTransport::close() { participant_->close(); }
bool DdsTransport::connected() const { return participant_->connected(); }
void DdsTransport::set_connection_handler(std::function<void(const ConnectionEvent&)> handler) {
  participant_->set_connection_handler(std::move(handler));
}
protocol::PoolInfo DdsTransport::allocate(const protocol::Allocate& request) { return participant_->allocate(request); }
protocol::PoolInfo DdsTransport::attach(const std::string& pool) { return participant_->attach(pool); }
std::vector<protocol::PoolInfo> DdsTransport::list_pools() { return participant_->list_pools(); }

std::vector<protocol::StatsEntry> DdsTransport::stats() {
  throw ProtocolError(ErrorCode::InvalidArgument, "the DDS transport has no server, so no server counters");
}

void DdsTransport::subscribe(const std::string& pool, SubscriptionHandlers handlers) {
  participant_->subscribe(pool, std::move(handlers));
}
void DdsTransport::unsubscribe(const std::string& pool) { participant_->unsubscribe(pool); }

protocol::WriteAck DdsTransport::write(const std::string& pool, std::int64_t present_at_ns,
                                       std::vector<protocol::ElementRange> ranges) {
  return participant_->write(pool, present_at_ns, std::move(ranges));
}

ClockSample DdsTransport::clock_ping() { return participant_->clock_ping(); }
std::string DdsTransport::member() const { return participant_->member(); }
std::string DdsTransport::clock_reference() const { return participant_->clock_reference(); }

std::optional<protocol::BarrierRelease> DdsTransport::barrier(const protocol::BarrierArrive& arrive,
                                                              std::chrono::milliseconds timeout) {
  return participant_->barrier(arrive, timeout);
}

}  // namespace aquapool::client
