#include "client/ctl/room_commands.hpp"

#include <chrono>
#include <iomanip>
#include <thread>

#include "room/room_control.hpp"

namespace aquapool::client::ctl {

namespace {

using Clock = std::chrono::steady_clock;

void follow_logs(const room::RoomControl& room, const RoomCommand& command, std::ostream& out) {
  auto [text, end] = room.logs(command.name, command.bytes);
  out << text << std::flush;
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(command.seconds));
  while (command.seconds <= 0 || Clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    std::tie(text, end) = room.logs(command.name, 1 << 20, end);
    out << text << std::flush;
  }
}

}  // namespace

int run_room_command(const RoomCommand& command, const std::string& token, std::ostream& out) {
  room::ControlOptions options;
  options.token = token;
  options.update_hz = command.update_hz;
  const auto timeout = std::chrono::milliseconds(static_cast<std::int64_t>(command.timeout_s * 1000));
  options.draw_timeout = options.stop_timeout = timeout;
  room::RoomControl room(command.file, options);

  if (command.op == "up") {
    out << "room " << command.file.string() << ": " << room.config().displays.size() << " display(s), aquapoold at "
        << room.plan().server_address << "\n";
    const double seconds = room.up(out);
    out << "every display draws, " << std::fixed << std::setprecision(2) << seconds << " s after the start\n";
    room::print_status(room.status(), out);
    return 0;
  }
  if (command.op == "status") {
    room::print_status(room.status(), out);
    return 0;
  }
  if (command.op == "logs") {
    if (command.follow) {
      follow_logs(room, command, out);
    } else {
      out << room.logs(command.name, command.bytes).first;
    }
    return 0;
  }
  if (command.op == "restart") {
    room.restart(command.name);
    out << command.name << ": restarted\n";
    return 0;
  }
  if (command.op == "down") {
    const auto report = room.down();
    out << report.stopped << " process(es) stopped; " << report.left.size() << " left running\n";
    for (const auto& left : report.left) out << "  still running: " << left << "\n";
    for (const auto& host : report.unreachable) out << "  host " << host << ": its agent did not answer\n";
    return report.left.empty() && report.unreachable.empty() ? 0 : 1;
  }
  throw std::runtime_error("room: unknown command '" + command.op + "'");
}

}  // namespace aquapool::client::ctl
