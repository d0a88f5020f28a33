#pragma once
// The one way a test starts a real process: a binary with its arguments (no shell, so
// no quoting), its output appended to a file, waits that poll
// for a readiness line or condition (tests/support/eventually.hpp), and a stop that
// reaps it. The destructor kills and reaps whatever still runs, so no path out of a
// test leaves a child behind; the child also dies with the thread that started it
// (PR_SET_PDEATHSIG), so start processes from the test's own thread.
//
//   test::Process node({.argv = {AQUAPOOL_NODE, "--server", address}});
//   node.wait_for_output("presenting");
//   EXPECT_EQ(node.stop(), 0);                    // SIGTERM, SIGKILL after a grace
//   const auto run = test::run({AQUAPOOL_CTL_PATH, "list"});   // to its end
//
// The process leads a process group of its own, and signals go to the whole group, so
// a shell's children or a bench's servers go with it. Methods may be called from
// several threads (a thread that reads lines while the test stops the process).

#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <sys/types.h>

#include "tests/support/eventually.hpp"

namespace aquapool::test {

struct ProcessOptions {
  std::vector<std::string> argv{};     // argv[0]: the executable's path
  std::filesystem::path output{};      // appended to; empty: a temporary file removed with the Process
  bool split_stderr = false;           // stderr to errors_path() instead of the output (a peer's log
                                       // kept apart from the lines it speaks on stdout)
  bool stdin_pipe = false;             // say() and close_input() feed its stdin; otherwise /dev/null
};

class Process {
 public:
  // Starts it; throws std::runtime_error when it cannot.
  explicit Process(ProcessOptions options);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  // False once it has ended (and been reaped).
  bool running();
  // Its exit code, or -signal if a signal ended it; empty while it runs.
  std::optional<int> exit_status();

  // Polls `ready` until it holds. Throws std::runtime_error naming `what` and showing
  // the output when the process ends first or `bound` passes.
  void wait_until(std::string_view what, const std::function<bool()>& ready, PollBound bound = {});
  // wait_until its output holds `text`.
  void wait_for_output(std::string_view text, PollBound bound = {});
  // The next whole line of its output after the last one this returned; throws
  // std::runtime_error once it has ended with no line left, or after `bound`.
  std::string next_line(PollBound bound = {});

  // A line to its stdin (ProcessOptions::stdin_pipe).
  void say(std::string_view line);
  // Closes its stdin: end of input, a peer's cue to exit.
  void close_input();

  // Waits up to `bound` for it to end, then SIGKILLs it; returns exit_status().
  int wait(std::chrono::milliseconds bound = kHangGuard);
  // SIGCONT (in case a test stopped it), SIGTERM, and SIGKILL after `grace`.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));
  // SIGKILL now: no goodbye, as a crash or a power cut.
  int kill();
  // Sends a signal to its group without waiting (e.g. SIGSTOP).
  void signal(int signal_number);

  std::string output() const;
  std::string errors() const;
  const std::filesystem::path& output_path() const { return output_; }
  std::filesystem::path errors_path() const { return output_.string() + ".stderr"; }

 private:
  ProcessOptions options_;
  std::filesystem::path temporary_directory_;  // set when the Process chose the output file
  std::filesystem::path output_;
  pid_t pid_ = -1;
  int stdin_ = -1;
  mutable std::mutex mutex_;  // guards the reaping (status_)
  std::optional<int> status_;
  std::size_t read_offset_ = 0;  // next_line()'s place in the output
  std::string pending_;          // read, not yet returned as a line
};

// What a process that ran to its end did.
struct RunResult {
  int exit_code = 0;   // -signal if killed
  std::string output;  // stdout and stderr together
};

// Runs `argv` to its end, killed after `bound` (a hang guard).
RunResult run(std::vector<std::string> argv, std::chrono::milliseconds bound = kHangGuard);

// The whole of a text file; empty if it does not exist.
std::string read_text(const std::filesystem::path& path);

// A fresh private directory under the system's temporary directory, named after `stem`.
std::filesystem::path make_temp_directory(const std::string& stem);

}  // namespace aquapool::test
