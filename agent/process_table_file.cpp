#include "agent/process_table_file.hpp"

#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

namespace aquapool::agent {

using nlohmann::json;

std::vector<WantedProcess> wanted_processes(const Supervisor& supervisor) {
  std::vector<WantedProcess> wanted;
  for (const auto& [name, record] : supervisor.processes()) {
    if (record.state == ProcessState::Stopped || record.state == ProcessState::Exited) continue;
    wanted.push_back({name, record.argv, record.policy});
  }
  return wanted;
}

void save_process_table(const std::filesystem::path& file, const std::vector<WantedProcess>& processes) {
  json table = json::array();
  for (const auto& p : processes) {
    table.push_back({{"name", p.name}, {"argv", p.argv}, {"restart", restart_policy_name(p.policy)}});
  }
  const auto partial = file.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::trunc);
    out << json{{"processes", table}}.dump(1) << "\n";
    if (!out.flush()) throw ProcessTableError("cannot write " + partial);
  }
  if (std::rename(partial.c_str(), file.c_str()) != 0) throw ProcessTableError("cannot replace " + file.string());
}

std::vector<WantedProcess> load_process_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return {};
  const auto bad = [&](const std::string& where, const std::string& problem) {
    return ProcessTableError(file.string() + ": " + where + ": " + problem);
  };
  json table;
  try {
    table = json::parse(in);
  } catch (const json::parse_error& e) {
    throw bad("(file)", std::string("not JSON: ") + e.what());
  }
  if (!table.is_object() || !table.contains("processes") || !table.at("processes").is_array()) {
    throw bad("processes", "missing, or not an array");
  }
  std::vector<WantedProcess> wanted;
  const auto& entries = table.at("processes");
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string where = "processes[" + std::to_string(i) + "]";
    const auto& entry = entries[i];
    if (!entry.is_object() || !entry.contains("name") || !entry.at("name").is_string()) {
      throw bad(where + ".name", "missing, or not a string");
    }
    WantedProcess p;
    p.name = entry.at("name").get<std::string>();
    if (!entry.contains("argv") || !entry.at("argv").is_array() || entry.at("argv").empty()) {
      throw bad(where + ".argv", "missing, or not a non-empty array");
    }
    for (const auto& arg : entry.at("argv")) {
      if (!arg.is_string()) throw bad(where + ".argv", "holds a value that is not a string");
      p.argv.push_back(arg.get<std::string>());
    }
    const auto policy = restart_policy_from_name(entry.value("restart", std::string()));
    if (!policy) throw bad(where + ".restart", "not always, on-failure or never");
    p.policy = *policy;
    wanted.push_back(std::move(p));
  }
  return wanted;
}

}  // namespace aquapool::agent
