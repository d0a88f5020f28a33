// aquapool-ctl: inspect and poke the pools of a running aquapoold, or of a DDS domain.
//   aquapool-ctl --server 127.0.0.1:7400 --token-file token --role admin list
//   aquapool-ctl --transport dds --dds-domain 3 watch fan
//   aquapool-ctl ... dump POOL | write POOL INDEX JSON | watch POOL [--count N] [--seconds S] | stats
//   aquapool-ctl room check FILE      (offline: no server needed)
//   aquapool-ctl --token-file T room up|status|down FILE | logs FILE NAME [--follow] | restart FILE NAME
//   aquapool-ctl --token-file T agent [--agent HOST:PORT] status | start NAME ARGV... | stop NAME | restart NAME
//                                     | logs NAME [--bytes N] | stop-all

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "client/ctl/agent_commands.hpp"
#include "client/ctl/commands.hpp"
#include "client/server_address.hpp"
#include "client/ctl/room_check.hpp"
#include "client/ctl/room_commands.hpp"
#include "client/transport_cli.hpp"

namespace {

using aquapool::protocol::ProtocolError;

}  // namespace

int main(int argc, char** argv) {
  // Logs go to stderr so that stdout carries only the command's output.
  spdlog::set_default_logger(spdlog::stderr_color_mt("aquapool-ctl"));
  spdlog::set_level(spdlog::level::warn);

  CLI::App app{"aquapool-ctl: list, dump, write and watch the pools of an aquapoold"};
  app.require_subcommand(1);
  aquapool::client::TransportFlags transport;
  std::string role = "node";
  aquapool::client::add_transport_options(app, transport);
  app.add_option("--role", role, "role to connect as")->capture_default_str();

  app.add_subcommand("list", "pools with kind, element size, count and version");
  std::string pool;
  std::uint32_t index = 0;
  std::string fields;
  auto* dump = app.add_subcommand("dump", "a pool's elements as JSON, with version and commit time");
  dump->add_option("POOL", pool)->required();
  auto* write = app.add_subcommand("write", "merge JSON fields onto one element; prints the new version");
  write->add_option("POOL", pool)->required();
  write->add_option("INDEX", index)->required();
  write->add_option("JSON", fields, "fields to replace, e.g. '{\"eye\":[0,1.7,0]}'")->required();
  auto* stats = app.add_subcommand("stats", "the server's counters: connections, commits, bytes, errors, journal");
  auto* watch = app.add_subcommand("watch", "print each update: version, commits, changed values, latency");
  watch->add_option("POOL", pool)->required();
  aquapool::client::ctl::WatchLimits limits;
  watch->add_option("--count", limits.count, "stop after this many updates");
  watch->add_option("--seconds", limits.seconds, "stop after this long");

  auto* room = app.add_subcommand("room", "a room config (docs/ROOM.md)");
  room->require_subcommand(1);
  std::string room_file;
  auto* room_check = room->add_subcommand("check", "check a room config without starting anything");
  room_check->add_option("FILE", room_file)->required();
  aquapool::client::ctl::RoomCommand room_command;
  std::vector<CLI::App*> room_lifecycle;
  const auto lifecycle = [&](const char* op, const std::string& what) {
    auto* sub = room->add_subcommand(op, what + " (through each host's agent; needs --token-file)");
    sub->add_option("FILE", room_command.file, "the room config")->required();
    room_lifecycle.push_back(sub);
    return sub;
  };
  auto* room_up = lifecycle("up", "check the room, start aquapoold, then the nodes, and wait until every display draws");
  room_up->add_option("--timeout", room_command.timeout_s, "seconds to wait for every display")->capture_default_str();
  room_up->add_option("--rate", room_command.update_hz, "the animator's commits per second")->capture_default_str();
  lifecycle("status", "one line a process: host, state, restarts, fps, drawn version, missed presents, sync");
  auto* room_logs = lifecycle("logs", "a process's newest output");
  room_logs->add_option("NAME", room_command.name, "aquapoold, animator, tracker or a display")->required();
  room_logs->add_option("--bytes", room_command.bytes, "at most this much of what is there")->capture_default_str();
  room_logs->add_flag("--follow", room_command.follow, "keep printing what it writes");
  room_logs->add_option("--seconds", room_command.seconds, "--follow: stop after this long (0: until interrupted)");
  lifecycle("restart", "stop a process and start it again")
      ->add_option("NAME", room_command.name, "aquapoold, animator, tracker or a display")->required();
  lifecycle("down", "stop every process of the room, nodes first, and check that none is left")
      ->add_option("--timeout", room_command.timeout_s, "seconds to wait for the last one")->capture_default_str();

  aquapool::client::ctl::AgentCommand agent_command;
  auto* agent = app.add_subcommand("agent", "a host's aquapool-agent (docs/AGENT.md); needs --token-file");
  agent->require_subcommand(1);
  agent->add_option("--agent", agent_command.address, "HOST:PORT of the agent")->capture_default_str();
  agent->add_subcommand("status", "the agent's processes: state, pid, restarts, last exit");
  auto* agent_start = agent->add_subcommand("start", "start a process: NAME, then its command line");
  agent_start->add_option("NAME", agent_command.name)->required();
  agent_start->add_option("ARGV", agent_command.argv, "the command and its arguments")->required();
  agent_start->add_option("--restart", agent_command.restart, "always | on-failure | never")->capture_default_str();
  agent_start->prefix_command();  // everything after NAME is the process's, options too
  for (const char* op : {"stop", "restart"}) {
    agent->add_subcommand(op, std::string(op) + " a process")->add_option("NAME", agent_command.name)->required();
  }
  auto* agent_logs = agent->add_subcommand("logs", "a process's newest output");
  agent_logs->add_option("NAME", agent_command.name)->required();
  agent_logs->add_option("--bytes", agent_command.bytes, "at most this much")->capture_default_str();
  agent->add_subcommand("stop-all", "stop every process the agent runs");

  CLI11_PARSE(app, argc, argv);

  try {
    if (agent->parsed()) {
      for (auto* sub : agent->get_subcommands()) agent_command.op = sub->get_name();
      if (transport.token_file.empty()) throw std::invalid_argument("agent: --token-file is required");
      aquapool::client::ctl::run_agent_command(agent_command, aquapool::client::read_token_file(transport.token_file),
                                               std::cout);
      return 0;
    }
    for (auto* sub : room_lifecycle) {
      if (!sub->parsed()) continue;
      room_command.op = sub->get_name();
      if (transport.token_file.empty()) throw std::invalid_argument("room " + room_command.op + ": --token-file is required");
      return aquapool::client::ctl::run_room_command(
          room_command, aquapool::client::read_token_file(transport.token_file), std::cout);
    }
    if (room_check->parsed()) {
      aquapool::client::ctl::check_room(room_file, std::cout);
      return 0;
    }
    if (write->parsed() && transport.transport == "dds") {
      // Over DDS a pool's state lives in its writer, and ctl exits at once: late
      // joiners would never see the value, and a pool that has a writer would get a
      // second one numbering the same versions (docs/DDS.md).
      throw std::invalid_argument("write over DDS: the pool's state lives in its writing process, which ctl is not; "
                                  "write from the process that owns the pool");
    }
    auto options = aquapool::client::client_options(transport);
    options.client_name = "aquapool-ctl";
    options.role = role;
    // One-shot commands fail rather than wait for a server that went away.
    options.reconnect = watch->parsed();
    aquapool::client::Client client(options);
    if (dump->parsed()) {
      aquapool::client::ctl::dump_pool(client, pool, std::cout);
    } else if (write->parsed()) {
      aquapool::client::ctl::write_element(client, pool, index, fields, std::cout);
    } else if (stats->parsed()) {
      aquapool::client::ctl::print_stats(client, std::cout);
    } else if (watch->parsed()) {
      aquapool::client::ctl::watch_pool(client, pool, limits, std::cout);
    } else {
      aquapool::client::ctl::list_pools(client, std::cout);
    }
  } catch (const ProtocolError& error) {
    std::cerr << "aquapool-ctl: " << error.what() << '\n';  // what() starts with the error's name
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "aquapool-ctl: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
