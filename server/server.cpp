#include "server/server.hpp"

#include <boost/asio/ip/address.hpp>
#include <spdlog/spdlog.h>
#include <stdexcept>

#include "server/session.hpp"

namespace aquapool::server {

namespace asio = boost::asio;

namespace {

asio::ip::tcp::endpoint listen_endpoint(const ServerOptions& options, bool has_token) {
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options.listen_address, ec);
  if (ec) throw std::runtime_error("--listen " + options.listen_address + " is not an IP address");
  if (!address.is_loopback() && !has_token) {
    throw std::runtime_error("refusing to listen on " + options.listen_address +
                             " without a token: pass --token-file, or listen on 127.0.0.1");
  }
  return {address, options.port};
}

protocol::AccessRights make_rights(const ServerConfig& config) {
  return config.roles ? protocol::AccessRights(*config.roles) : protocol::AccessRights::defaults();
}

}  // namespace

Server::Server(asio::io_context& io, ServerOptions options, const ServerConfig& config)
    : options_(std::move(options)),
      authenticator_(options_.token),
      rights_(make_rights(config)),
      pools_(options_.max_message_size),
      barriers_(io, options_.barrier_timeout, options_.barrier_present_lead, metrics_,
                [this](MemberId member, const protocol::BarrierRelease& release) {
                  if (Session* session = sessions_.find(member)) session->send_barrier_release(release);
                }),
      context_{options_, authenticator_, rights_, pools_, barriers_, sessions_, metrics_, fanout_sends_},
      listener_(io, listen_endpoint(options_, authenticator_.has_token()), context_),
      sweep_(io, sessions_, sweep_period(options_)) {
  if (!options_.journal_dir.empty()) {
    journal_ = std::make_unique<Journal>(io, options_, metrics_);
    journal_->restore(pools_);
    pools_.set_log(journal_.get());
  }
  // A restored pool the config also declares is kept if its shape matches.
  for (const auto& declared : config.pools) {
    auto result = pools_.allocate({declared.name, declared.kind, declared.element_count, declared.element_size});
    if (const auto* error = std::get_if<protocol::Error>(&result)) {
      throw std::runtime_error("pool '" + declared.name + "': " + error->message);
    }
  }
  sweep_.start();
  listener_.start();
  spdlog::info("aquapoold listening on {}:{} ({} pools declared, {})", options_.listen_address, port(),
               config.pools.size(), authenticator_.has_token() ? "token required" : "no token, loopback only");
  if (!fanout_sends_.batched()) {
    spdlog::info("aquapoold: a commit's fan-out makes one send() per subscriber (no io_uring: {})",
                 fanout_sends_.why_not_batched());
  }
}

void Server::stop() {
  spdlog::info("stopping: closing {} sessions", sessions_.size());
  listener_.stop();
  sweep_.stop();
  barriers_.stop();
  sessions_.stop_all();
  if (journal_) journal_->close();
}

}  // namespace aquapool::server
