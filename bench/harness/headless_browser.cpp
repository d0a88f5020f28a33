#include "bench/harness/headless_browser.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <openssl/evp.h>

#include "bench/harness/http_client.hpp"

namespace aquapool::bench::harness {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

}  // namespace

struct HeadlessBrowser::DevTools {
  net::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};
};

HeadlessBrowser::HeadlessBrowser(const std::string& url, const std::string& window,
                                 const std::filesystem::path& log_dir)
    : profile_(std::filesystem::temp_directory_path() / ("aquapool-chromium-" + std::to_string(getpid()) + "-" +
                                                         std::to_string(reinterpret_cast<std::uintptr_t>(this)))),
      devtools_(std::make_unique<DevTools>()) {
  std::string size = window;
  std::replace(size.begin(), size.end(), 'x', ',');
  const auto log = log_dir / "chromium.log";
  std::filesystem::create_directories(log_dir);
  std::filesystem::remove(log);
  process_ = std::make_unique<ChildProcess>(ChildSpec{
      .program = kPath,
      .args = {"--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--remote-debugging-port=0",
               "--user-data-dir=" + profile_.string(), "--window-size=" + size, url},
      .env = {},
      .netns = {},
      .log_file = log.string()});
  std::string port;
  const auto until = [&](const char* what, const std::function<bool()>& ready) {
    for (const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30); !ready();) {
      if (!process_->running()) throw std::runtime_error("chromium ended before " + std::string(what) + "; see " + log.string());
      if (std::chrono::steady_clock::now() > deadline) throw std::runtime_error("no " + std::string(what) + " in 30 s");
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  };
  until("DevTools port", [&] {
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // "DevTools listening on ws://127.0.0.1:PORT/devtools/browser/ID"
    const std::string listening = "DevTools listening on ws://127.0.0.1:";
    const auto at = text.find(listening);
    if (at == std::string::npos) return false;
    const auto digits = at + listening.size();
    port = text.substr(digits, text.find('/', digits) - digits);
    return !port.empty();
  });
  // The page's own DevTools endpoint (the browser's endpoint does not evaluate).
  std::string page_socket;
  until("page target", [&] {
    const auto targets = nlohmann::json::parse(
        http_request(static_cast<unsigned short>(std::stoi(port)), "GET", "/json/list").body, nullptr, false);
    if (!targets.is_array()) return false;
    for (const auto& t : targets) {
      if (t.value("type", "") == "page" && t.contains("webSocketDebuggerUrl")) {
        page_socket = t["webSocketDebuggerUrl"].get<std::string>();
        return true;
      }
    }
    return false;
  });
  const auto path = page_socket.substr(page_socket.find('/', std::string("ws://").size()));
  tcp::resolver resolver(devtools_->io);
  beast::get_lowest_layer(devtools_->ws).expires_after(std::chrono::seconds(10));
  beast::get_lowest_layer(devtools_->ws).connect(resolver.resolve("127.0.0.1", port));
  devtools_->ws.read_message_max(64 * 1024 * 1024);
  devtools_->ws.handshake("127.0.0.1:" + port, path);
}

HeadlessBrowser::~HeadlessBrowser() {
  beast::error_code ignored;
  beast::get_lowest_layer(devtools_->ws).socket().close(ignored);
  process_.reset();
  std::error_code left_behind;
  std::filesystem::remove_all(profile_, left_behind);
}

nlohmann::json HeadlessBrowser::call(const std::string& method, const nlohmann::json& params) {
  const int id = next_id_++;
  auto& lowest = beast::get_lowest_layer(devtools_->ws);
  lowest.expires_after(std::chrono::seconds(30));
  devtools_->ws.text(true);
  devtools_->ws.write(net::buffer(nlohmann::json{{"id", id}, {"method", method}, {"params", params}}.dump()));
  // Events (console messages, ...) may come before the reply; a reply has our id.
  for (;;) {
    beast::flat_buffer buffer;
    devtools_->ws.read(buffer);
    const auto message = nlohmann::json::parse(beast::buffers_to_string(buffer.data()), nullptr, false);
    if (!message.is_object() || message.value("id", 0) != id) continue;
    if (message.contains("error")) throw std::runtime_error("DevTools " + method + ": " + message["error"].dump());
    return message["result"];
  }
}

nlohmann::json HeadlessBrowser::evaluate(const std::string& expression) {
  const auto result = call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}});
  if (result.contains("exceptionDetails")) {
    throw std::runtime_error("the page threw evaluating " + expression + ": " + result["exceptionDetails"].dump());
  }
  return result["result"].value("value", nlohmann::json());
}

void HeadlessBrowser::screenshot(const std::filesystem::path& png) {
  const auto data = call("Page.captureScreenshot", {{"format", "png"}})["data"].get<std::string>();
  std::string bytes(data.size() / 4 * 3, '\0');
  const int n = EVP_DecodeBlock(reinterpret_cast<unsigned char*>(bytes.data()),
                                reinterpret_cast<const unsigned char*>(data.data()), static_cast<int>(data.size()));
  if (n < 0) throw std::runtime_error("DevTools sent a screenshot that is not base64");
  // EVP_DecodeBlock counts the padding as bytes.
  const auto padding = static_cast<std::size_t>(std::count(data.end() - std::min<std::ptrdiff_t>(2, static_cast<std::ptrdiff_t>(data.size())), data.end(), '='));
  bytes.resize(static_cast<std::size_t>(n) - padding);
  std::ofstream(png, std::ios::binary) << bytes;
}

}  // namespace aquapool::bench::harness
