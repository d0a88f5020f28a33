#pragma once
// The one place where a Cyclone DDS return code becomes an error. Every C call of
// client/dds goes through check() (the wrappers of client/dds/dds_entity.hpp,
// dds_qos.hpp, dds_waitset.hpp and take_samples.hpp do it for their callers): a
// negative dds_return_t, or a negative entity handle, which is one, throws DdsError.
//
// DdsError is a protocol::ProtocolError, so a caller of the transport sees the
// client's usual codes — Internal for an entity Cyclone would not make, Timeout for a
// write it gave up on, as each wrapper says — and its message names what the
// transport was doing, the C function and Cyclone's words for the code:
//
//   creating the pool shape topic (dds_create_topic): Bad parameter
//
// Stateless, so any thread may call it.

#include <string>
#include <string_view>

#include <dds/dds.h>

#include "protocol/error.hpp"

namespace aquapool::client::dds {

class DdsError : public protocol::ProtocolError {
 public:
  DdsError(protocol::ErrorCode code, std::string_view doing, std::string_view call, dds_return_t retcode);

  // The C function that failed, such as "dds_create_topic".
  const std::string& call() const noexcept { return call_; }
  // What it returned, such as DDS_RETCODE_BAD_PARAMETER.
  dds_return_t retcode() const noexcept { return retcode_; }

 private:
  std::string call_;
  dds_return_t retcode_;
};

// `result` unchanged when it is not negative. `doing` is what the transport used the
// call for ("creating the pool shape topic"), `call` the C function's name.
dds_return_t check(dds_return_t result, std::string_view doing, std::string_view call,
                   protocol::ErrorCode code = protocol::ErrorCode::Internal);

}  // namespace aquapool::client::dds
