#pragma once
// The ProtocolError a call throws, so a test can check its code and its whole message.

#include <gtest/gtest.h>

#include "protocol/error.hpp"

namespace aquapool::pools::testing {

template <typename F>
protocol::ProtocolError thrown_by(F&& f) {
  try {
    f();
  } catch (const protocol::ProtocolError& e) {
    return e;
  }
  ADD_FAILURE() << "no ProtocolError was thrown";
  return protocol::ProtocolError(protocol::ErrorCode::Internal, "nothing thrown");
}

}  // namespace aquapool::pools::testing
