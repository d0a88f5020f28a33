#include "relay/fault_script.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace aquapool::relay {
namespace {

constexpr std::int64_t kMaxMilliseconds = 24LL * 3600 * 1000;  // a script is a test, not a service

class LineParser {
 public:
  LineParser(std::string where, std::vector<std::string> words) : where_(std::move(where)), words_(std::move(words)) {}

  [[noreturn]] void fail(const std::string& what) const { throw FaultScriptError(where_ + ": " + what); }

  const std::string& word(std::size_t i, const char* what) const {
    if (i >= words_.size()) fail(std::string("missing ") + what);
    return words_[i];
  }
  void expect_count(std::size_t min, std::size_t max) const {
    if (words_.size() < min || words_.size() > max) {
      fail("'" + words_[1] + "' takes " + std::to_string(min - 2) +
           (max > min ? "–" + std::to_string(max - 2) : std::string()) + " argument(s), got " +
           std::to_string(words_.size() - 2));
    }
  }
  std::chrono::milliseconds milliseconds(std::size_t i, const char* what) const {
    const auto& text = word(i, what);
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < 0 || value > kMaxMilliseconds) {
      fail(std::string(what) + " '" + text + "' is not a whole number of milliseconds in 0.." +
           std::to_string(kMaxMilliseconds));
    }
    return std::chrono::milliseconds(value);
  }
  double probability(std::size_t i) const {
    const auto& text = word(i, "probability");
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value < 0 || value >= 1) {
      fail("drop probability '" + text + "' is not a number in [0, 1)");
    }
    return value;
  }
  std::uint64_t bytes_per_s(std::size_t i) const {
    const auto& text = word(i, "bytes per second");
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || (value != 0 && value < 1000)) {
      fail("throttle '" + text + "' is not 0 (unlimited) or a whole number of bytes per second >= 1000");
    }
    return value;
  }
  bool on_off(std::size_t i) const {
    const auto& text = word(i, "on or off");
    if (text == "on") return true;
    if (text == "off") return false;
    fail("blackhole takes 'on' or 'off', not '" + text + "'");
  }

 private:
  std::string where_;
  std::vector<std::string> words_;
};

FaultStep parse_step(const LineParser& line, const std::vector<std::string>& words) {
  using Action = FaultStep::Action;
  FaultStep step;
  step.at = line.milliseconds(0, "step time");
  const auto& command = line.word(1, "command");
  if (command == "delay") {
    line.expect_count(3, 4);
    step.action = Action::Delay;
    step.delay = line.milliseconds(2, "delay");
    if (words.size() > 3) step.jitter = line.milliseconds(3, "jitter");
    if (step.jitter > step.delay) line.fail("jitter " + words[3] + " ms exceeds the delay " + words[2] + " ms");
  } else if (command == "drop") {
    line.expect_count(3, 4);
    step.action = Action::Drop;
    step.probability = line.probability(2);
    if (words.size() > 3) step.retransmit_timeout = line.milliseconds(3, "retransmission timeout");
    if (step.retransmit_timeout.count() == 0) line.fail("retransmission timeout must be at least 1 ms");
  } else if (command == "blackhole") {
    line.expect_count(3, 3);
    step.action = Action::Blackhole;
    step.on = line.on_off(2);
  } else if (command == "throttle") {
    line.expect_count(3, 3);
    step.action = Action::Throttle;
    step.bytes_per_s = line.bytes_per_s(2);
  } else if (command == "cut" || command == "clear") {
    line.expect_count(2, 2);
    step.action = command == "cut" ? Action::Cut : Action::Clear;
  } else {
    line.fail("'" + command + "' is not a command (delay, drop, blackhole, throttle, cut, clear, or a loop line)");
  }
  return step;
}

}  // namespace

void FaultStep::apply(FaultState& state) const {
  switch (action) {
    case Action::Delay:
      state.delay = delay;
      state.jitter = jitter;
      break;
    case Action::Drop:
      state.drop_probability = probability;
      state.retransmit_timeout = retransmit_timeout;
      break;
    case Action::Blackhole: state.blackhole = on; break;
    case Action::Throttle: state.bandwidth_bytes_per_s = bytes_per_s; break;
    case Action::Clear: state = FaultState{}; break;
    case Action::Cut: break;
  }
}

std::string FaultStep::describe() const {
  switch (action) {
    case Action::Delay: return "delay " + std::to_string(delay.count()) + " ± " + std::to_string(jitter.count()) + " ms";
    case Action::Drop:
      return "drop " + std::to_string(probability) + " (RTO " + std::to_string(retransmit_timeout.count()) + " ms)";
    case Action::Blackhole: return std::string("blackhole ") + (on ? "on" : "off");
    case Action::Throttle: return "throttle " + std::to_string(bytes_per_s) + " B/s";
    case Action::Cut: return "cut";
    case Action::Clear: return "clear";
  }
  return "?";
}

FaultScript parse_fault_script(const std::string& text, const std::string& source) {
  FaultScript script;
  std::istringstream lines(text);
  std::string raw;
  for (std::size_t number = 1; std::getline(lines, raw); ++number) {
    if (const auto hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
    std::istringstream fields(raw);
    std::vector<std::string> words;
    for (std::string w; fields >> w;) words.push_back(w);
    if (words.empty()) continue;
    const LineParser line(source + ":" + std::to_string(number), words);
    if (script.loop) line.fail("nothing may follow the loop line");
    if (words[0] == "loop") {
      line.expect_count(2, 2);
      const auto period = line.milliseconds(1, "loop period");
      if (period.count() == 0) line.fail("loop period must be at least 1 ms");
      if (!script.steps.empty() && period < script.steps.back().at) {
        line.fail("loop period " + words[1] + " ms is shorter than the last step's time");
      }
      script.loop = period;
      continue;
    }
    auto step = parse_step(line, words);
    if (!script.steps.empty() && step.at < script.steps.back().at) {
      line.fail("step time " + words[0] + " ms is earlier than the step before it");
    }
    script.steps.push_back(step);
  }
  if (script.steps.empty()) throw FaultScriptError(source + ": the script has no steps");
  return script;
}

FaultScript load_fault_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FaultScriptError(path + ": cannot read the fault script");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_fault_script(text.str(), path);
}

}  // namespace aquapool::relay
