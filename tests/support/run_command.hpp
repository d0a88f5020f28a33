#pragma once
// Runs a shell command to its end for tests that check a binary's exit status and
// what it printed (aquapool-ctl, aquapool-relay, aquapoold's start-up errors).

#include <string>

#include "tests/support/process.hpp"

namespace aquapool::test {

// The exit status in a wait() status word, or -signal if the process was killed.
int exit_code_of(int wait_status);

// `command` through /bin/sh with stderr joined to stdout; throws std::runtime_error
// when it cannot be started.
RunResult run_command(const std::string& command);

}  // namespace aquapool::test
