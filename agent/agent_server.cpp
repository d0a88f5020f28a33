#include "agent/agent_server.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <fstream>
#include <map>
#include <stdexcept>

#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <spdlog/spdlog.h>

#include "agent/argv_variables.hpp"
#include "agent/control_protocol.hpp"
#include "agent/plain_name.hpp"
#include "protocol/auth_proof.hpp"
#include "protocol/hex.hpp"

namespace aquapool::agent {

namespace asio = boost::asio;
using asio::ip::tcp;
using nlohmann::json;

namespace {

json failure(const std::string& error) { return {{"ok", false}, {"error", error}}; }

const std::string& name_field(const json& request, const std::string& op) {
  if (!request.contains("name") || !request.at("name").is_string() ||
      !is_plain_name(request.at("name").get_ref<const std::string&>())) {
    throw std::invalid_argument(op + ": 'name' must be 1 to 64 letters, digits, '.', '_' or '-', not starting with '.'");
  }
  return request.at("name").get_ref<const std::string&>();
}

// Every `variable` in `arg` replaced by `value`.
std::string substitute(std::string arg, const std::string& variable, const std::string& value) {
  for (auto at = arg.find(variable); at != std::string::npos; at = arg.find(variable, at + value.size())) {
    arg.replace(at, variable.size(), value);
  }
  return arg;
}

}  // namespace

// One caller: the handshake, then one request and its reply at a time.
class AgentServer::Session : public std::enable_shared_from_this<Session> {
 public:
  friend class AgentServer;
  Session(AgentServer& agent, tcp::socket socket)
      : agent_(agent), socket_(std::move(socket)), login_timer_(socket_.get_executor()), input_(kMaxLine) {}

  void start() {
    nonce_ = protocol::fresh_nonce();
    login_timer_.expires_after(agent_.options_.login_timeout);
    login_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
      if (!ec && !self->logged_in_) self->close();
    });
    send(hello(agent_.options_.name, nonce_), false);
  }

 private:
  void send(const json& message, bool then_close) {
    auto line = std::make_shared<std::string>(message.dump() + "\n");
    asio::async_write(socket_, asio::buffer(*line),
                      [self = shared_from_this(), line, then_close](const boost::system::error_code& ec, std::size_t) {
                        if (ec || then_close) return self->close();
                        self->read();
                      });
  }

  void read() {
    asio::async_read_until(socket_, input_, '\n',
                           [self = shared_from_this()](const boost::system::error_code& ec, std::size_t size) {
                             if (ec) {
                               // Also a line longer than kMaxLine: the buffer is full.
                               if (ec == asio::error::not_found) self->send(failure("a line longer than 64 KiB"), true);
                               else self->close();
                               return;
                             }
                             std::string line(asio::buffers_begin(self->input_.data()),
                                              asio::buffers_begin(self->input_.data()) + static_cast<std::ptrdiff_t>(size));
                             self->input_.consume(size);
                             self->line(line);
                           });
  }

  void line(const std::string& text) {
    json message;
    try {
      message = json::parse(text);
    } catch (const json::parse_error& e) {
      return send(failure(std::string("not JSON: ") + e.what()), !logged_in_);
    }
    if (!logged_in_) return check_login(message);
    send(agent_.handle(message), false);
  }

  void check_login(const json& message) {
    std::string error;
    const auto handshake = parse_login(message, error);
    if (!handshake) return send(failure(error), true);
    if (!agent_.authenticator_.verify(*handshake, nonce_)) {
      spdlog::warn("agent: refused {} ({}): its proof was not made with this agent's token for this connection",
                   handshake->client_name, remote());
      return send(failure("auth_failed: the proof does not match this agent's token and this connection's nonce"),
                  true);
    }
    logged_in_ = true;
    login_timer_.cancel();
    const auto proof = agent_.authenticator_.welcome_proof(handshake->client_nonce, nonce_);
    send({{"ok", true}, {"proof", protocol::to_hex(proof)}}, false);
  }

  std::string remote() const {
    boost::system::error_code ec;
    const auto peer = socket_.remote_endpoint(ec);
    return ec ? "?" : peer.address().to_string() + ":" + std::to_string(peer.port());
  }

  void close() {
    boost::system::error_code ignored;
    socket_.shutdown(tcp::socket::shutdown_both, ignored);
    login_timer_.cancel();
    socket_.close(ignored);
  }

  AgentServer& agent_;
  tcp::socket socket_;
  asio::steady_timer login_timer_;
  asio::streambuf input_;
  protocol::Nonce nonce_{};
  bool logged_in_ = false;
};

AgentServer::AgentServer(asio::io_context& io, AgentOptions options)
    : io_(io),
      options_(std::move(options)),
      authenticator_(options_.token),
      acceptor_(io),
      children_(io, SIGCHLD),
      restart_timer_(io),
      supervisor_(options_.backoff) {
  if (options_.token.empty()) {
    throw std::runtime_error("the agent needs a token (--token-file): it starts and stops processes");
  }
  if (options_.log_dir.empty()) throw std::runtime_error("the agent needs a log directory (--log-dir)");
  const tcp::endpoint endpoint(asio::ip::make_address(options_.listen), options_.port);
  acceptor_.open(endpoint.protocol());
  acceptor_.set_option(tcp::acceptor::reuse_address(true));
  boost::system::error_code ec;
  acceptor_.bind(endpoint, ec);
  if (ec) throw std::runtime_error("cannot listen on " + options_.listen + ":" + std::to_string(options_.port) + ": " + ec.message());
  acceptor_.listen();
  std::filesystem::create_directories(options_.log_dir);
  wait_children();
  resume();
  accept();
}

AgentServer::~AgentServer() {
  for (const auto& [pid, name] : running_) ::kill(-static_cast<pid_t>(pid), SIGKILL);
}

std::uint16_t AgentServer::port() const { return acceptor_.local_endpoint().port(); }

void AgentServer::accept() {
  acceptor_.async_accept([this](const boost::system::error_code& ec, tcp::socket socket) {
    if (ec) return;  // closed: stopping
    auto session = std::make_shared<Session>(*this, std::move(socket));
    std::erase_if(sessions_, [](const auto& weak) { return weak.expired(); });
    sessions_.push_back(session);
    session->start();
    accept();
  });
}

json AgentServer::handle(const json& request) {
  if (!request.is_object() || !request.contains("op") || !request.at("op").is_string()) {
    return failure("a request is an object with an 'op' (start, stop, restart, status, logs, stop_all)");
  }
  const auto op = request.at("op").get<std::string>();
  try {
    if (op == "status") return status();
    if (op == "start") return start(request);
    if (op == "stop" || op == "restart") {
      const auto& name = name_field(request, op);
      if (const auto pid = supervisor_.stop(name)) terminate(*pid);
      if (op == "restart") {
        const auto& record = *supervisor_.find(name);
        supervisor_.add(name, record.argv, record.policy);
        start_due();
      }
      save_table();
      return {{"ok", true}};
    }
    if (op == "logs") return logs(request);
    if (op == "stop_all") {
      int stopped = 0;
      for (const auto& [name, record] : supervisor_.processes()) {
        if (record.state == ProcessState::Stopped || record.state == ProcessState::Exited) continue;
        if (const auto pid = supervisor_.stop(name)) terminate(*pid);
        ++stopped;
      }
      save_table();
      return {{"ok", true}, {"stopped", stopped}};
    }
  } catch (const std::exception& e) {
    return failure(e.what());
  }
  return failure("unknown op '" + op + "' (start, stop, restart, status, logs, stop_all)");
}

json AgentServer::start(const json& request) {
  const auto& name = name_field(request, "start");
  std::vector<std::string> argv;
  if (request.contains("argv") && request.at("argv").is_array()) {
    for (const auto& arg : request.at("argv")) {
      if (!arg.is_string()) throw std::invalid_argument("start: 'argv' must be an array of strings");
      argv.push_back(arg.get<std::string>());
    }
  }
  if (argv.empty()) throw std::invalid_argument("start: 'argv' must be a non-empty array of strings");
  const auto policy_name = request.value("restart", std::string("on-failure"));
  const auto policy = restart_policy_from_name(policy_name);
  if (!policy) throw std::invalid_argument("start: 'restart' is '" + policy_name + "', not always, on-failure or never");
  if (stopping_) throw std::invalid_argument("start: the agent is stopping");
  if (const auto* running = supervisor_.find(name);
      running && running->state != ProcessState::Stopped && running->state != ProcessState::Exited) {
    throw std::invalid_argument("start: '" + name + "' is " + state_name(running->state) + "; stop it first");
  }

  // The process's own folder holds the files it was given (a config that exists only
  // in the caller's room file); arguments name it as ${FILES}, and the agent's token
  // file — the room's token, wherever this host keeps it — as ${TOKEN_FILE}.
  const auto folder = options_.log_dir / "run" / name;
  if (request.contains("files")) {
    const auto& files = request.at("files");
    if (!files.is_object()) throw std::invalid_argument("start: 'files' must be an object of file name to content");
    for (const auto& [file, content] : files.items()) {
      if (!is_plain_name(file)) throw std::invalid_argument("start: files: '" + file + "' is not a plain file name");
      if (!content.is_string()) throw std::invalid_argument("start: files." + file + ": the content must be a string");
    }
    std::filesystem::create_directories(folder);
    for (const auto& [file, content] : files.items()) {
      std::ofstream out(folder / file, std::ios::binary | std::ios::trunc);
      out << content.get_ref<const std::string&>();
      if (!out.flush()) throw std::runtime_error("start: cannot write " + (folder / file).string());
    }
  }
  for (auto& arg : argv) {
    arg = substitute(substitute(std::move(arg), kFilesVariable, folder.string()), kTokenFileVariable,
                     options_.token_file.string());
  }
  if (argv.front().find('/') == std::string::npos && !options_.program_dir.empty()) {
    const auto beside = options_.program_dir / argv.front();
    if (::access(beside.c_str(), X_OK) == 0) argv.front() = beside.string();
  }
  supervisor_.add(name, std::move(argv), *policy);
  start_due();
  save_table();
  return {{"ok", true}, {"pid", supervisor_.find(name)->pid}};
}

json AgentServer::logs(const json& request) const {
  const auto& name = name_field(request, "logs");
  const auto found = logs_.find(name);
  if (found == logs_.end()) throw std::invalid_argument("logs: no process '" + name + "'");
  const auto& log = *found->second;
  constexpr std::uint64_t kMost = 1 << 20;
  auto bytes = request.value("bytes", std::uint64_t{64 * 1024});
  // A follower names the count it has seen, and gets what came after it (what was
  // rotated away meanwhile is lost to it).
  if (request.contains("since")) {
    const auto since = request.at("since");
    if (!since.is_number_unsigned()) throw std::invalid_argument("logs: 'since' must be a byte count");
    bytes = log.written() - std::min(log.written(), since.get<std::uint64_t>());
  }
  return {{"ok", true}, {"log", log.tail(std::min(bytes, kMost))}, {"end", log.written()}};
}

void AgentServer::save_table() const {
  try {
    save_process_table(options_.log_dir / "processes.json", wanted_processes(supervisor_));
  } catch (const ProcessTableError& e) {
    // Running on is better than refusing the caller; an agent started again would
    // start an older set of processes, which the warning says.
    spdlog::warn("agent: {} (a restarted agent would not know the latest processes)", e.what());
  }
}

void AgentServer::resume() {
  const auto file = options_.log_dir / "processes.json";
  std::vector<WantedProcess> wanted;
  try {
    wanted = load_process_table(file);
  } catch (const ProcessTableError& e) {
    const auto aside = file.string() + ".unreadable";
    std::filesystem::rename(file, aside);
    spdlog::error("agent: {}; moved to {}, starting none of its processes", e.what(), aside);
    return;
  }
  for (auto& p : wanted) {
    if (!is_plain_name(p.name)) {
      spdlog::error("agent: {}: '{}' is not a process name; not started", file.string(), p.name);
      continue;
    }
    spdlog::info("agent: starting {} again, as {} had it", p.name, file.string());
    supervisor_.add(p.name, std::move(p.argv), p.policy);
  }
  start_due();
}

std::vector<server::Metrics::Sample> AgentServer::metric_samples() const {
  std::vector<server::Metrics::Sample> samples;
  std::map<std::string, int> by_state;
  for (const auto state : {ProcessState::Running, ProcessState::Waiting, ProcessState::Failing, ProcessState::Exited,
                           ProcessState::Stopped}) {
    by_state[state_name(state)] = 0;
  }
  const auto now = Clock::now();
  for (const auto& [name, record] : supervisor_.processes()) {
    ++by_state[state_name(record.state)];
    const std::string label = "{name=\"" + name + "\"}";
    samples.push_back({"aquapool_agent_process_up" + label, record.state == ProcessState::Running ? 1.0 : 0.0, false,
                       "1 while the process runs, 0 while it waits to restart, fails, has exited or was stopped"});
    samples.push_back({"aquapool_agent_process_restarts_total" + label,
                       static_cast<double>(record.starts > 0 ? record.starts - 1 : 0), true,
                       "times the agent started the process again after it exited"});
    const double uptime = record.state == ProcessState::Running
                              ? std::chrono::duration<double>(now - record.started).count() : 0.0;
    samples.push_back({"aquapool_agent_process_uptime_seconds" + label, uptime, false,
                       "how long the process has run since its last start; 0 unless it runs"});
  }
  for (const auto& [state, count] : by_state) {
    samples.push_back({"aquapool_agent_processes{state=\"" + state + "\"}", static_cast<double>(count), false,
                       "the agent's processes by state"});
  }
  return samples;
}

json AgentServer::status() const {
  json processes = json::array();
  for (const auto& [name, record] : supervisor_.processes()) {
    json entry = {{"name", name},
                  {"state", state_name(record.state)},
                  {"pid", record.pid},
                  {"restarts", record.starts > 0 ? record.starts - 1 : 0},
                  {"restart", restart_policy_name(record.policy)},
                  {"argv", record.argv}};
    if (record.last_exit) entry["last_exit"] = *record.last_exit;
    processes.push_back(std::move(entry));
  }
  return {{"ok", true}, {"agent", options_.name}, {"processes", processes}};
}

void AgentServer::start_due() {
  for (const auto& name : supervisor_.due(Clock::now())) spawn(name);
  arm_restart_timer();
}

void AgentServer::spawn(const std::string& name) {
  const auto& record = *supervisor_.find(name);
  auto& log = logs_[name];
  if (!log) log = std::make_unique<ProcessLog>(options_.log_dir, name, options_.log_limit);
  int output[2];
  if (::pipe2(output, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  std::vector<char*> argv;
  for (const auto& arg : record.argv) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  // Signals stay blocked from before the fork until the child has reset their handlers:
  // one that reached the child while it still ran the agent's handlers would go
  // through Asio's self-pipe, shared with the agent, and the agent would take a stop
  // meant for the child for its own.
  sigset_t all, before;
  sigfillset(&all);
  ::pthread_sigmask(SIG_SETMASK, &all, &before);
  const pid_t pid = ::fork();
  if (pid != 0) ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
  if (pid < 0) {
    ::close(output[0]);
    ::close(output[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // The child: its own process group (so a stop reaches what it starts too), its
    // output into the pipe, the agent's signal dispositions reset.
    ::setpgid(0, 0);
    // It dies with the agent: a killed agent leaves nothing running unsupervised.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() == 1) ::_exit(126);  // the agent died before the line above
    ::dup2(output[1], STDOUT_FILENO);
    ::dup2(output[1], STDERR_FILENO);
    // Nothing else of the agent's: Asio's sockets are not close-on-exec, and a child
    // holding the agent's listening socket would keep an agent started again after a
    // crash from binding its port until that child ended.
    ::close_range(3, ~0U, 0);
    for (int s = 1; s < NSIG; ++s) ::signal(s, SIG_DFL);  // SIGKILL and SIGSTOP refuse, harmlessly
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execvp(argv[0], argv.data());
    const std::string error = "aquapool-agent: cannot run " + record.argv.front() + ": " + std::strerror(errno) + "\n";
    (void)!::write(STDERR_FILENO, error.data(), error.size());
    ::_exit(127);
  }
  ::setpgid(pid, pid);
  ::close(output[1]);
  running_[pid] = name;
  supervisor_.started(name, pid, Clock::now());
  log->append("--- aquapool-agent: started pid " + std::to_string(pid) + "\n");
  spdlog::info("agent: started {} (pid {})", name, pid);
  read_output(pid, std::make_shared<asio::posix::stream_descriptor>(io_, output[0]),
              std::make_shared<std::array<char, 4096>>());
}

void AgentServer::read_output(std::int64_t pid, std::shared_ptr<asio::posix::stream_descriptor> pipe,
                              std::shared_ptr<std::array<char, 4096>> buffer) {
  pipe->async_read_some(asio::buffer(*buffer), [this, pid, pipe, buffer](const boost::system::error_code& ec,
                                                                          std::size_t size) {
    const auto found = running_.find(pid);
    const std::string name = found != running_.end() ? found->second : std::string();
    if (size > 0 && !name.empty()) logs_.at(name)->append(std::string_view(buffer->data(), size));
    if (ec) return;  // end of output: the process (and what it started) closed it
    read_output(pid, pipe, buffer);
  });
}

void AgentServer::wait_children() {
  children_.async_wait([this](const boost::system::error_code& ec, int) {
    if (ec) return;
    reap();
    if (!stopping_ || !running_.empty()) wait_children();
  });
}

void AgentServer::reap() {
  int status = 0;
  for (pid_t pid; (pid = ::waitpid(-1, &status, WNOHANG)) > 0;) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    const auto found = running_.find(pid);
    if (found == running_.end()) continue;
    spdlog::info("agent: {} (pid {}) exited with {}", found->second, pid, code);
    logs_.at(found->second)->append("--- aquapool-agent: exited with " + std::to_string(code) + "\n");
    running_.erase(found);
    if (const auto timer = kill_timers_.find(pid); timer != kill_timers_.end()) {
      timer->second->cancel();
      kill_timers_.erase(timer);
    }
    supervisor_.exited(pid, code, Clock::now());
  }
  if (stopping_) {
    if (running_.empty()) restart_timer_.cancel();  // nothing is left to wait for
    return;
  }
  arm_restart_timer();
}

void AgentServer::arm_restart_timer() {
  const auto next = supervisor_.next_due();
  if (!next || stopping_) return;
  restart_timer_.expires_at(*next);
  restart_timer_.async_wait([this](const boost::system::error_code& ec) {
    if (!ec) start_due();
  });
}

void AgentServer::terminate(std::int64_t pid) {
  ::kill(-static_cast<pid_t>(pid), SIGTERM);
  auto timer = std::make_shared<asio::steady_timer>(io_, options_.stop_grace);
  kill_timers_[pid] = timer;
  timer->async_wait([this, pid](const boost::system::error_code& ec) {
    if (!ec && running_.contains(pid)) ::kill(-static_cast<pid_t>(pid), SIGKILL);
  });
}

void AgentServer::stop() {
  stopping_ = true;
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  restart_timer_.cancel();
  for (const auto& weak : sessions_) {
    if (const auto session = weak.lock()) session->close();
  }
  for (const auto& [name, record] : supervisor_.processes()) {
    if (const auto pid = supervisor_.stop(name)) terminate(*pid);
  }
  if (running_.empty()) children_.cancel(ignored);
}

}  // namespace aquapool::agent
