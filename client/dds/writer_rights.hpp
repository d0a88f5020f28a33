#pragma once
// The reader side of the rights over DDS (docs/DDS.md, "Rights"): decides, per writer
// a sample came from, whether that writer's participant proved the shared token
// (client/dds/writer_credentials.hpp) and whether its role may write the pool, with
// the roles of protocol/access_rights.hpp. A refused writer is named in one warning
// per pool and reason; its samples are dropped before anything applies them.
//
// Thread-safe: the event thread and callers of allocate/attach both ask.

#include <map>
#include <mutex>
#include <set>
#include <string>
#include <string_view>
#include <utility>

#include <dds/dds.h>

#include "client/dds/writer_credentials.hpp"
#include "protocol/access_rights.hpp"

namespace aquapool::client::dds {

class WriterRights {
 public:
  WriterRights(std::string token, protocol::AccessRights rights) : token_(std::move(token)), rights_(std::move(rights)) {}

  // `publication` is the sample's dds_sample_info_t::publication_handle, `reader` the
  // reader that took it.
  bool may_write(dds_entity_t reader, dds_instance_handle_t publication, std::string_view pool);
  bool may_allocate(dds_entity_t reader, dds_instance_handle_t publication, std::string_view pool);
  // For barrier arrivals and clock samples: any role, as on TCP, but the token proven.
  bool authenticated(dds_entity_t reader, dds_instance_handle_t publication, std::string_view what);

 private:
  struct Writer {
    WriterIdentity identity;
    std::string participant;  // GUID in hex
  };
  enum class Need { Token, Write, Allocate };

  bool check(dds_entity_t reader, dds_instance_handle_t publication, std::string_view subject, Need need);
  // nullptr when the reader no longer matches that writer.
  const Writer* writer(dds_entity_t reader, dds_instance_handle_t publication);

  std::string token_;
  protocol::AccessRights rights_;
  std::mutex mutex_;
  std::map<dds_instance_handle_t, Writer> writers_;
  std::set<std::pair<dds_instance_handle_t, std::string>, std::less<>> warned_;  // writer, subject + reason
};

}  // namespace aquapool::client::dds
