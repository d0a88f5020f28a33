#include "tests/support/process.hpp"

#include <csignal>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace aquapool::test {
namespace {

using namespace std::chrono_literals;

int exit_code_of(int wait_status) {
  return WIFEXITED(wait_status) ? WEXITSTATUS(wait_status) : -WTERMSIG(wait_status);
}

int open_or_throw(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path.string());
  return fd;
}

}  // namespace

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::filesystem::path make_temp_directory(const std::string& stem) {
  std::string pattern = (std::filesystem::temp_directory_path() / (stem + "-XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

Process::Process(ProcessOptions options) : options_(std::move(options)) {
  if (options_.argv.empty()) throw std::invalid_argument("a process needs at least its executable");
  output_ = options_.output;
  if (output_.empty()) {
    temporary_directory_ = make_temp_directory("aquapool-process");
    output_ = temporary_directory_ / "output";
  }
  // Everything the child needs is made before fork(): after it, in a threaded parent,
  // the child may only make async-signal-safe calls.
  std::vector<char*> argv;
  for (auto& arg : options_.argv) argv.push_back(arg.data());
  argv.push_back(nullptr);
  const int out = open_or_throw(output_, O_WRONLY | O_CREAT | O_APPEND);
  const int err = options_.split_stderr ? open_or_throw(errors_path(), O_WRONLY | O_CREAT | O_APPEND) : out;
  int input[2] = {-1, -1};
  if (options_.stdin_pipe) {
    if (::pipe2(input, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  } else {
    input[0] = open_or_throw("/dev/null", O_RDONLY);
  }
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
    ::dup2(input[0], STDIN_FILENO);
    ::dup2(out, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  for (const int fd : {input[0], out}) ::close(fd);
  if (err != out) ::close(err);
  stdin_ = input[1];
  if (pid_ < 0) {
    if (stdin_ >= 0) ::close(stdin_);
    throw std::runtime_error("fork failed for " + options_.argv[0]);
  }
  ::setpgid(pid_, pid_);  // also here, so that a signal sent at once reaches the group
}

Process::~Process() {
  kill();
  close_input();
  if (!temporary_directory_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(temporary_directory_, ec);
  }
}

bool Process::running() { return !exit_status().has_value(); }

std::optional<int> Process::exit_status() {
  std::lock_guard lock(mutex_);
  if (!status_) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) status_ = exit_code_of(status);
  }
  return status_;
}

void Process::wait_until(std::string_view what, const std::function<bool()>& ready, PollBound bound) {
  bool is_ready = false;
  bool ended = false;
  poll_until([&] {
    // Asked before `ready`, so that whatever it did before it ended counts.
    ended = !running();
    is_ready = ready();
    return is_ready || ended;
  }, bound);
  if (is_ready) return;
  const std::string why = ended ? "it exited with status " + std::to_string(*exit_status())
                                : "it did not within " + std::to_string(bound.time.count()) + " ms";
  throw std::runtime_error(options_.argv[0] + ": waited for " + std::string(what) + ", but " + why + "; output:\n" +
                           output() + (options_.split_stderr ? "\nstderr:\n" + errors() : ""));
}

void Process::wait_for_output(std::string_view text, PollBound bound) {
  wait_until("'" + std::string(text) + "' in its output",
             [&] { return output().find(text) != std::string::npos; }, bound);
}

std::string Process::next_line(PollBound bound) {
  std::string line;
  const auto take_line = [&] {
    const auto end = pending_.find('\n');
    if (end == std::string::npos) return false;
    line = pending_.substr(0, end);
    pending_.erase(0, end + 1);
    return true;
  };
  if (take_line()) return line;
  bool got = false;
  bool ended = false;
  poll_until([&] {
    ended = !running();
    std::ifstream in(output_, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(read_offset_));
    const std::string more((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    pending_ += more;
    read_offset_ += more.size();
    got = take_line();
    return got || ended;
  }, bound);
  if (got) return line;
  throw std::runtime_error(options_.argv[0] + (ended ? " ended" : " said nothing within " +
                                                                      std::to_string(bound.time.count()) + " ms") +
                           " while a line was awaited");
}

void Process::say(std::string_view line) {
  const std::string text = std::string(line) + "\n";
  if (stdin_ < 0 || ::write(stdin_, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {
    throw std::runtime_error("could not write to the stdin of " + options_.argv[0]);
  }
}

void Process::close_input() {
  if (stdin_ >= 0) ::close(stdin_);
  stdin_ = -1;
}

int Process::wait(std::chrono::milliseconds bound) {
  if (!poll_until([&] { return !running(); }, {.time = bound, .interval = 5ms}).held) return kill();
  return *exit_status();
}

int Process::stop(std::chrono::milliseconds grace) {
  if (!running()) return *exit_status();
  signal(SIGCONT);
  signal(SIGTERM);
  return wait(grace);
}

int Process::kill() {
  std::lock_guard lock(mutex_);
  if (!status_) {
    ::kill(-pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    status_ = exit_code_of(status);
  }
  return *status_;
}

void Process::signal(int signal_number) {
  std::lock_guard lock(mutex_);
  if (!status_) ::kill(-pid_, signal_number);
}

std::string Process::output() const { return read_text(output_); }

std::string Process::errors() const { return read_text(errors_path()); }

RunResult run(std::vector<std::string> argv, std::chrono::milliseconds bound) {
  Process process({.argv = std::move(argv)});
  const int status = process.wait(bound);
  return {status, process.output()};
}

}  // namespace aquapool::test
