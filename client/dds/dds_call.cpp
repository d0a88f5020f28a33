#include "client/dds/dds_call.hpp"

namespace aquapool::client::dds {

DdsError::DdsError(protocol::ErrorCode code, std::string_view doing, std::string_view call, dds_return_t retcode)
    : ProtocolError(code, std::string(doing) + " (" + std::string(call) + "): " + dds_strretcode(retcode)),
      call_(call),
      retcode_(retcode) {}

dds_return_t check(dds_return_t result, std::string_view doing, std::string_view call, protocol::ErrorCode code) {
  if (result < 0) throw DdsError(code, doing, call, result);
  return result;
}

}  // namespace aquapool::client::dds
