#pragma once
// The reader side of the rights over DDS (docs/DDS.md, "Rights"): decides, per writer
// a sample came from, whether that writer's participant proved the shared token
// (client/dds/writer_credentials.hpp) and whether its role may write the pool, with
// the roles of protocol/access_rights.hpp. A refused writer is named in one warning
// per pool and reason; its samples are dropped before anything applies them.
//
// Writers are learnt from the DCPSPublication built-in topic, not from the reader's
// matched publications: a sample outlives its writer (a member released from a
// barrier may delete its participant before this one's event thread takes its
// arrival), and a writer gone from the matches could no longer be checked, so its
// last samples would be dropped. A publication announced there stays known for
// kRemembered after it left.
//
// Thread-safe: the event thread and callers of allocate/attach both ask.

#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include <dds/dds.h>

#include "client/dds/dds_entity.hpp"
#include "client/dds/ranked_mutex.hpp"
#include "client/dds/writer_credentials.hpp"
#include "protocol/access_rights.hpp"

namespace aquapool::client::dds {

class WriterRights {
 public:
  // Long enough for a gone writer's last samples to be taken by any reader of this
  // participant that is not stalled for longer.
  static constexpr std::chrono::seconds kRemembered{60};

  // Opens the built-in publication reader on `participant`.
  WriterRights(const Entity& participant, std::string token, protocol::AccessRights rights);
  WriterRights(const WriterRights&) = delete;
  WriterRights& operator=(const WriterRights&) = delete;

  // `publication` is the sample's dds_sample_info_t::publication_handle.
  bool may_write(dds_instance_handle_t publication, std::string_view pool);
  bool may_allocate(dds_instance_handle_t publication, std::string_view pool);
  // For barrier arrivals and clock samples: any role, as on TCP, but the token proven.
  bool authenticated(dds_instance_handle_t publication, std::string_view what);
  // Deletes the publication reader, so this no longer keeps the participant alive;
  // later checks know only the writers learnt before.
  void close();

 private:
  struct Writer {
    WriterIdentity identity;
    std::string participant;  // GUID in hex
    std::optional<std::chrono::steady_clock::time_point> left;
  };
  enum class Need { Token, Write, Allocate };

  bool check(dds_instance_handle_t publication, std::string_view subject, Need need);
  // nullptr when no such publication was ever announced (or it left long ago).
  const Writer* writer(dds_instance_handle_t publication);
  // Caller holds mutex_. Takes the publications announced or gone since the last call.
  void learn_publications();

  std::string token_;
  protocol::AccessRights rights_;
  RankedMutex mutex_{LockRank::WriterRights};
  Entity publications_;  // guarded by mutex_, since close() may run beside a check
  std::map<dds_instance_handle_t, Writer> writers_;
  std::set<std::pair<dds_instance_handle_t, std::string>, std::less<>> warned_;  // writer, subject + reason
};

}  // namespace aquapool::client::dds
