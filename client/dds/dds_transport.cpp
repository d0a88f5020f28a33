#include "client/dds/dds_transport.hpp"

#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <thread>

#include <dds/dds.h>
#include <spdlog/spdlog.h>

#include "client/data_files.hpp"
#include "client/dds/commit_assembler.hpp"
#include "client/dds/dds_call.hpp"
#include "client/dds/dds_entity.hpp"
#include "client/dds/dds_qos.hpp"
#include "client/dds/dds_waitset.hpp"
#include "client/dds/ranked_mutex.hpp"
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

// Every topic has the same QoS on both sides, so writers and readers always match.
dds::Qos pool_qos(const TransportOptions& options) {
  dds::Qos qos;
  qos.reliable(options.request_timeout)
      .durability(DDS_DURABILITY_TRANSIENT_LOCAL)
      .keep_last(static_cast<int32_t>(options.dds_history_depth));
  return qos;
}

std::uint64_t random_epoch() {
  std::random_device device;
  return (std::uint64_t{device()} << 32) | device();
}

// The samples of the pool topics that their writer's rights let through
// (client/dds/writer_rights.hpp); `allowed` is asked with the sample and its info.
template <typename Sample, typename Allowed, typename Each>
void take_allowed(const dds::Entity& reader, Allowed&& allowed, Each&& each) {
  dds::take_samples<Sample>(reader, [&](const Sample& sample, const dds_sample_info_t& info) {
    if (info.valid_data && allowed(sample, info)) each(sample);
  });
}

}  // namespace

std::string default_dds_config_path() { return data_file("deploy/cyclonedds-loopback.xml").string(); }

// One subscription: its own readers (so TRANSIENT_LOCAL replays the pool's current
// state to it alone) and the assembler that turns their samples into commits.
struct DdsSubscription {
  protocol::PoolInfo shape;
  SubscriptionHandlers handlers;
  dds::Entity element_reader;  // empty once the first snapshot is built (collect())
  dds::Entity marker_reader;
  std::optional<dds::CommitAssembler> assembler;
  std::optional<std::uint64_t> writer_epoch;  // of the markers these readers took
  bool snapshot_delivered = false;
};

// The participant and its pool topics: made by connect(), let go by close(). Shared, so
// that a call still using them as close() runs keeps them until it is done.
struct PoolTopics {
  dds::Entity participant;
  dds::Entity shape;
  dds::Entity marker;
  std::map<protocol::PoolKind, dds::Entity> elements;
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
    if (topics_) return;
    // As the server's handshake: an unknown role fails authentication.
    if (rights_table_.find(options_.role) == nullptr) {
      throw ProtocolError(ErrorCode::AuthFailed, "role '" + options_.role + "' is not known (DDS roles: node, writer, admin)");
    }
    const auto config_path = options_.dds_config.empty() ? default_dds_config_path() : options_.dds_config;
    auto topics = std::make_shared<PoolTopics>();
    topics->participant = dds::create_participant(static_cast<dds_domainid_t>(options_.dds_domain), config_path);
    const auto& participant = topics->participant;
    writer_rights_.emplace(participant, options_.token, rights_table_);
    const auto guid = dds::guid_of(participant);
    dds::ParticipantGuid participant_guid{};
    std::copy(std::begin(guid.v), std::end(guid.v), participant_guid.begin());
    member_ = dds::guid_hex(participant_guid);
    credentials_ = dds::writer_credentials(options_.token, participant_guid, options_.client_name, options_.role);
    const auto qos = pool_qos(options_);
    topics->shape = dds::create_topic(participant, aquapool_dds_PoolShape_desc, "aquapool_pool_shape", qos.get());
    topics->marker =
        dds::create_topic(participant, aquapool_dds_CommitMarker_desc, "aquapool_commit_marker", qos.get());
    for (const auto kind : {protocol::PoolKind::Projector, protocol::PoolKind::Pipe, protocol::PoolKind::Sensor,
                            protocol::PoolKind::Data}) {
      const auto name = "aquapool_" + std::string(pools::kind_name(kind)) + "_element";
      topics->elements[kind] = dds::create_topic(participant, aquapool_dds_ElementSample_desc, name, qos.get());
    }
    // The pool writers open with the first allocate or write (writer_of): a process
    // that only reads publishes nothing on the pool topics, which DDS Security's
    // permissions can then forbid it (deploy/dds-security/).
    waitset_.emplace(participant);
    sync_ = std::make_shared<dds::SyncChannels>(participant, *waitset_, credentials_, member_, options_.request_timeout,
                                                *writer_rights_, [this](const std::string& reference) {
                                                  reference_changed(reference);
                                                });
    topics_ = std::move(topics);
    event_thread_ = std::thread([this] { event_loop(); });
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      if (closed_) return;
      closed_ = true;
      if (waitset_) waitset_->wake();
    }
    if (sync_) sync_->close();
    snapshot_cv_.notify_all();
    if (event_thread_.joinable()) event_thread_.join();
    std::lock_guard lock(mutex_);
    // Letting go of every entity deletes the participant, and the domain if it was the
    // last in it; a call still under way that holds one (a write, a barrier) delays
    // that until it lets go (client/dds/dds_entity.hpp).
    for (const auto& [name, subscription] : subscriptions_) close_readers(*subscription);
    subscriptions_.clear();
    sync_.reset();
    {
      std::lock_guard writers_lock(writers_mutex_);
      writers_closed_ = true;
      writers_.clear();
    }
    if (writer_rights_) writer_rights_->close();
    waitset_.reset();
    topics_.reset();
  }

  bool connected() const {
    std::lock_guard lock(mutex_);
    return topics_ && !closed_;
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
    const auto topics = connected_topics();
    // Opened before the discovery wait, so readers have matched them by the first write.
    const auto shape_writer = writer_of(topics->shape, "aquapool_pool_shape");
    writer_of(topics->marker, "aquapool_commit_marker");
    writer_of(topics->elements.at(request.kind), "the element topic");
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
    dds::write(*shape_writer, &shape, "publishing the pool shape");
    write_marker(*topics, request.name, 0, protocol::steady_now_ns(), 0, {}, {});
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
    waitset_->wake();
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
    const auto topics = connected_topics();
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
    const auto element_writer = writer_of(topics->elements.at(state.info().kind), "the element topic");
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
        dds::write(*element_writer, &sample, "writing an element");
        changed.push_back(sample.index);
      }
      values.insert(values.end(), range.bytes.begin(), range.bytes.end());
    }
    write_marker(*topics, pool, version, commit_time, present_at_ns, changed, values);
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
  // The lock order is mutex_, write_mutex_, writers_mutex_ (client/dds/ranked_mutex.hpp).
  mutable dds::RankedMutex mutex_{dds::LockRank::TransportState};
  std::condition_variable_any snapshot_cv_;
  bool closed_ = false;
  std::shared_ptr<const PoolTopics> topics_;  // guarded by mutex_
  std::optional<dds::Waitset> waitset_;  // from connect() to close(); waited on by the event thread
  std::string credentials_;  // USER_DATA of every writer (client/dds/writer_credentials.hpp)
  dds::RankedMutex writers_mutex_{dds::LockRank::Writers};
  bool writers_closed_ = false;
  // Topic → this participant's writer; shared, so a write under way keeps its writer.
  std::map<dds_entity_t, std::shared_ptr<const dds::Entity>> writers_;
  std::thread event_thread_;
  std::function<void(const ConnectionEvent&)> connection_handler_;
  std::map<std::string, protocol::PoolInfo> known_;  // attached or allocated here, by name
  dds::RankedMutex write_mutex_{dds::LockRank::PoolWrites};  // guards written_ and the writes themselves
  std::map<std::string, pools::Pool> written_;       // this process's view as a writer
  std::map<std::string, std::shared_ptr<DdsSubscription>> subscriptions_;

  std::shared_ptr<const PoolTopics> connected_topics() const {
    std::lock_guard lock(mutex_);
    if (closed_ || !topics_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is not connected");
    return topics_;
  }

  // connect() refused roles that do not exist.
  std::shared_ptr<dds::SyncChannels> sync() const {
    std::lock_guard lock(mutex_);
    if (closed_ || !sync_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is not connected");
    return sync_;
  }

  const protocol::RoleRights& own_rights() const { return *rights_table_.find(options_.role); }

  // Opens the topic's writer on first use; credentials_ is set, in connect(), before.
  std::shared_ptr<const dds::Entity> writer_of(const dds::Entity& topic, const std::string& topic_name) {
    std::lock_guard lock(writers_mutex_);
    if (writers_closed_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is closed");
    if (const auto found = writers_.find(topic.get()); found != writers_.end()) return found->second;
    auto qos = pool_qos(options_);
    qos.user_data(credentials_);
    try {
      auto writer = std::make_shared<const dds::Entity>(dds::create_writer(topic, qos.get()));
      return writers_.emplace(topic.get(), std::move(writer)).first->second;
    } catch (const dds::DdsError& error) {
      if (error.retcode() != DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) throw;
      throw ProtocolError(ErrorCode::PermissionDenied,
                          "DDS Security's permissions do not let this participant publish " + topic_name);
    }
  }

  void write_marker(const PoolTopics& topics, const std::string& pool, std::uint64_t version,
                    std::int64_t commit_time_ns, std::int64_t present_at_ns, std::vector<std::uint32_t> elements,
                    protocol::Bytes values) {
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
    dds::write(*writer_of(topics.marker, "aquapool_commit_marker"), &marker, "writing a commit marker");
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
    dds::Entity shape_reader;
    dds::Entity marker_reader;
    {
      std::lock_guard lock(mutex_);
      if (closed_ || !topics_) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport is not connected");
      const auto qos = pool_qos(options_);
      shape_reader = dds::create_reader(topics_->shape, qos.get());
      marker_reader = dds::create_reader(topics_->marker, qos.get());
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
      // The readers keep the participant alive: a close() must not wait out the search.
      if (closing()) throw ProtocolError(ErrorCode::ShuttingDown, "the DDS transport closed while looking for pools");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    for (auto& [name, info] : shapes) {
      if (const auto found = versions.find(name); found != versions.end()) info.version = found->second;
    }
    return shapes;
  }

  bool closing() const {
    std::lock_guard lock(mutex_);
    return closed_;
  }

  std::optional<protocol::PoolInfo> find_published(const std::string& pool, std::chrono::milliseconds wait) {
    auto shapes = published(wait, pool);
    const auto found = shapes.find(pool);
    if (found == shapes.end()) return std::nullopt;
    return found->second;
  }

  // Caller holds mutex_.
  void open_readers(DdsSubscription& subscription) {
    auto qos = pool_qos(options_);
    // A reader keeps more than the writer's durable depth so that a burst between two
    // takes does not overwrite samples the assembler still needs.
    qos.keep_last(static_cast<int32_t>(options_.dds_history_depth * 64));
    subscription.element_reader = dds::create_reader(topics_->elements.at(subscription.shape.kind), qos.get());
    subscription.marker_reader = dds::create_reader(topics_->marker, qos.get());
    waitset_->watch(subscription.element_reader);
    waitset_->watch(subscription.marker_reader);
    subscription.assembler.emplace(subscription.shape);
  }

  // Caller holds mutex_.
  static void close_readers(DdsSubscription& subscription) {
    subscription.element_reader.reset();
    subscription.marker_reader.reset();
  }

  // Caller holds mutex_. Feeds one subscription's new samples to its assembler.
  Delivery collect(const std::shared_ptr<DdsSubscription>& subscription) {
    auto& assembler = *subscription->assembler;
    const auto& name = subscription->shape.name;
    // Another pool's samples are skipped silently; a writer not allowed to write this
    // one is named once (client/dds/writer_rights.hpp).
    const auto from_writer_of_pool = [&](const auto& sample, const dds_sample_info_t& info) {
      return name == sample.pool && writer_rights_->may_write(info.publication_handle, name);
    };
    if (subscription->element_reader) take_allowed<aquapool_dds_ElementSample>(
        subscription->element_reader, from_writer_of_pool,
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
        subscription->marker_reader, from_writer_of_pool,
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
      subscription->element_reader.reset();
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
      waitset_->wait(dds::SyncChannels::kHeartbeatEvery);
      std::vector<Delivery> deliveries;
      {
        std::lock_guard lock(mutex_);
        if (closed_) return;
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
