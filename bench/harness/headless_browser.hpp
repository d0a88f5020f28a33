#pragma once
// Headless Chromium (Debian's chromium) driven over the DevTools protocol: how the
// console's bench and tests look at its page as a browser shows it. The browser
// starts on a page, with a profile of its own and a DevTools port it picks itself
// (--remote-debugging-port=0, read back from its log); evaluate() runs JavaScript in
// the page and returns the value as JSON, screenshot() writes a PNG.
//
//   if (!HeadlessBrowser::installed()) ... HeadlessBrowser::kMissing
//   HeadlessBrowser browser("http://127.0.0.1:7480/", "1280x900", out_dir);
//   const auto tiles = browser.evaluate("document.querySelectorAll('.display').length");
//
// One thread. Each call waits at most 30 s and throws std::runtime_error naming what
// it waited for. The browser is stopped (and its profile removed) with the object.

#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/harness/child_process.hpp"

namespace aquapool::bench::harness {

class HeadlessBrowser {
 public:
  static constexpr const char* kPath = "/usr/bin/chromium";
  static constexpr const char* kMissing = "/usr/bin/chromium is not installed (Debian package chromium)";
  static bool installed() { return std::filesystem::exists(kPath); }

  // `window` as WIDTHxHEIGHT; the browser's log goes to `log_dir`/chromium.log.
  HeadlessBrowser(const std::string& url, const std::string& window, const std::filesystem::path& log_dir);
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
  std::unique_ptr<ChildProcess> process_;
  std::unique_ptr<DevTools> devtools_;
  int next_id_ = 1;
};

}  // namespace aquapool::bench::harness
