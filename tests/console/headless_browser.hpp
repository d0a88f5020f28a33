#pragma once
// Headless Chromium (Debian's chromium) driven over the DevTools protocol: the one way
// a console test looks at the page as a browser shows it. The browser starts on a
// page, with a profile of its own and a DevTools port it picks itself
// (--remote-debugging-port=0, read back from its stderr); evaluate() runs JavaScript
// in the page and returns the value as JSON, screenshot() writes a PNG.
//
//   if (!test::HeadlessBrowser::installed()) GTEST_SKIP() << test::HeadlessBrowser::kMissing;
//   test::HeadlessBrowser browser("http://127.0.0.1:7480/", "1200x800");
//   const auto frames = browser.evaluate("document.querySelectorAll('.display').length");
//
// One thread; every call waits at most its bound and throws std::runtime_error
// naming what it waited for.

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace aquapool::test {

class HeadlessBrowser {
 public:
  static constexpr const char* kPath = "/usr/bin/chromium";
  static constexpr const char* kMissing = "/usr/bin/chromium is not installed (Debian package chromium): skipped";
  static bool installed() { return std::filesystem::exists(kPath); }

  // `window` as WIDTHxHEIGHT.
  HeadlessBrowser(const std::string& url, const std::string& window);
  ~HeadlessBrowser();
  HeadlessBrowser(const HeadlessBrowser&) = delete;
  HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

  // The value of `expression` in the page (awaited if it is a promise).
  nlohmann::json evaluate(const std::string& expression);
  void screenshot(const std::filesystem::path& png);

 private:
  nlohmann::json call(const std::string& method, const nlohmann::json& params);

  struct DevTools;
  std::filesystem::path profile_;
  std::unique_ptr<Process> process_;
  std::unique_ptr<DevTools> devtools_;
  int next_id_ = 1;
};

}  // namespace aquapool::test
