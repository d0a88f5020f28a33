#pragma once
// DisplaySource over the frame taps of this host: display NAME is the tap
// node::tap_name(run_id, NAME), as `aquapool-bench cluster` names them. A tap is
// opened when first read and opened again when it vanished (its node stopped and a
// new one started), so a console may start before or outlive its nodes.
//
// Called from one thread (the console's I/O thread).

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "console/display_source.hpp"

namespace aquapool::console {

class TapDisplaySource : public DisplaySource {
 public:
  explicit TapDisplaySource(std::string run_id);

  DisplayReading read(const std::string& display) override;

 private:
  std::string run_id_;
  std::string host_;
  struct OpenTap {
    node::FrameTapReader reader;
    std::uint64_t inode;  // of the file it mapped
  };
  std::map<std::string, std::unique_ptr<OpenTap>> readers_;
};

}  // namespace aquapool::console
