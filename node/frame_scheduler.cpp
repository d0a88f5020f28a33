#include "node/frame_scheduler.hpp"

namespace aquapool::node {

PoolVersionPtr StatePick::from(const StateHistory& history) const {
  switch (rule) {
    case Rule::Newest:
      return history.newest();
    case Rule::StampedBefore:
      return history.newest_stamped_before(stamp_limit_ns);
    case Rule::AtVersion:
      return history.at_version(version);
  }
  return nullptr;
}

}  // namespace aquapool::node
