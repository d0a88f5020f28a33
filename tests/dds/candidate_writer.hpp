#pragma once
// A bare participant that writes aquapool_clock_candidate with credentials made with a
// token of the test's choosing, below the transport: for the tests that need a peer
// that offers itself as clock reference and never answers, or a writer that leaves
// while its sample is still unread. It also reads the clock pings sent to whom it
// offered, so that a test knows a ping is waiting for it. The domain should have been
// opened by a transport first, so that the participant shares its config.

#include <cstddef>
#include <map>
#include <string>

#include <dds/dds.h>

namespace aquapool::client::dds {

class CandidateWriter {
 public:
  CandidateWriter(dds_domainid_t domain, const std::string& token, const std::string& client_name);
  ~CandidateWriter();
  CandidateWriter(const CandidateWriter&) = delete;
  CandidateWriter& operator=(const CandidateWriter&) = delete;

  void offer(const std::string& member);
  // How many clock pings to `member` this participant has received so far.
  std::size_t pings_to(const std::string& member);
  // Deletes the writer, as a participant that exits cleanly does: its candidates turn
  // NOT_ALIVE at once.
  void withdraw();
  // Deletes the whole participant.
  void leave();

 private:
  dds_entity_t participant_ = 0;
  dds_entity_t writer_ = 0;
  dds_entity_t request_reader_ = 0;
  std::map<std::string, std::size_t> pings_;  // by the reference they were sent to
};

}  // namespace aquapool::client::dds
