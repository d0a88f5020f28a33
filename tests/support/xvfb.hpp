#pragma once
// An X server of a test's own (Debian's xvfb), on a display number it picks itself
// (-displayfd): the one way a test gets an X display. Xvfb writes that number to
// stdout; what it logs (the numbers it found taken, on a host running other X
// servers) goes to stderr, kept apart, so the number is never mistaken.
//
//   if (!test::Xvfb::installed()) GTEST_SKIP() << test::Xvfb::kMissing;
//   test::Xvfb x("640x480x24");
//   run({"/usr/bin/env", "DISPLAY=" + x.display(), ...});

#include <chrono>
#include <filesystem>
#include <string>

#include "tests/support/process.hpp"

namespace aquapool::test {

class Xvfb {
 public:
  static constexpr const char* kPath = "/usr/bin/Xvfb";
  static constexpr const char* kMissing = "/usr/bin/Xvfb is not installed (Debian package xvfb)";
  static bool installed() { return std::filesystem::exists(kPath); }

  // `screen` as Xvfb's -screen 0 wants it: WIDTHxHEIGHTxDEPTH.
  explicit Xvfb(const std::string& screen)
      : process_({.argv = {kPath, "-displayfd", "1", "-screen", "0", screen, "-nolisten", "tcp"}, .split_stderr = true}) {
    display_ = ":" + process_.next_line({.time = std::chrono::seconds(30)});
  }
  const std::string& display() const { return display_; }

 private:
  Process process_;
  std::string display_;
};

}  // namespace aquapool::test
