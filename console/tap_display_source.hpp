#pragma once
// DisplaySource over the frame taps of this host: display NAME is the tap
// node::tap_name(run_id, NAME), as `aquapool-bench cluster` names them. A tap is
// opened when first read and opened again when it vanished (its node stopped and a
// new one started), so a console may start before or outlive its nodes.
//
// The node's status (sync mode, fps, stopped) is not in the tap: `status_of`, when
// given, supplies it (NodeStatusFeed, from the pool server).
//
// Called from one thread (the console's I/O thread).

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "console/display_source.hpp"

namespace aquapool::console {

class TapDisplaySource : public DisplaySource {
 public:
  using StatusOf = std::function<std::optional<node::NodeStatus>(const std::string& display)>;

  explicit TapDisplaySource(std::string run_id, StatusOf status_of = {});

  DisplayReading read(const std::string& display) override;

 private:
  std::string run_id_;
  StatusOf status_of_;
  std::string host_;
  struct OpenTap {
    node::FrameTapReader reader;
    std::uint64_t inode;  // of the file it mapped
  };
  std::map<std::string, std::unique_ptr<OpenTap>> readers_;
};

}  // namespace aquapool::console
