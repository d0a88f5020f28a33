// The agent's process table on disk: what it writes it reads back, and a table it did
// not write is refused naming the entry, never half-read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "agent/process_table_file.hpp"

namespace aquapool::agent {
namespace {

class ProcessTableFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("aquapool-table-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path file() const { return dir_ / "processes.json"; }
  std::filesystem::path dir_;
};

TEST_F(ProcessTableFileTest, WhatIsSavedLoadsBack) {
  const std::vector<WantedProcess> table = {{"aquapoold", {"/usr/bin/aquapoold", "--port", "7400"}, RestartPolicy::OnFailure},
                                            {"table", {"aquapool-node", "--display", "0"}, RestartPolicy::Always}};
  save_process_table(file(), table);
  const auto loaded = load_process_table(file());
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded[1].name, "table");
  EXPECT_EQ(loaded[1].argv, table[1].argv);
  EXPECT_EQ(loaded[1].policy, RestartPolicy::Always);
  EXPECT_FALSE(std::filesystem::exists(file().string() + ".partial"));
}

TEST_F(ProcessTableFileTest, NoFileIsAnEmptyTable) { EXPECT_TRUE(load_process_table(file()).empty()); }

TEST_F(ProcessTableFileTest, OnlyProcessesToRunAreWanted) {
  Supervisor supervisor;
  supervisor.add("runs", {"sleep", "60"}, RestartPolicy::OnFailure);
  supervisor.add("stopped", {"sleep", "60"}, RestartPolicy::OnFailure);
  (void)supervisor.stop("stopped");
  const auto wanted = wanted_processes(supervisor);
  ASSERT_EQ(wanted.size(), 1u);
  EXPECT_EQ(wanted[0].name, "runs");
}

TEST_F(ProcessTableFileTest, ATableItDidNotWriteIsRefusedNamingTheEntry) {
  const struct {
    const char* text;
    const char* error;
  } rows[] = {
      {"not json", "(file): not JSON"},
      {"[]", "processes: missing, or not an array"},
      {R"({"processes": {}})", "processes: missing, or not an array"},
      {R"({"processes": [{"argv": ["x"]}]})", "processes[0].name: missing"},
      {R"({"processes": [{"name": "a", "argv": []}]})", "processes[0].argv: missing, or not a non-empty array"},
      {R"({"processes": [{"name": "a", "argv": ["x", 2]}]})", "processes[0].argv: holds a value that is not a string"},
      {R"({"processes": [{"name": "a", "argv": ["x"], "restart": "often"}]})", "processes[0].restart: not always"},
  };
  for (const auto& row : rows) {
    std::ofstream(file(), std::ios::trunc) << row.text;
    try {
      (void)load_process_table(file());
      ADD_FAILURE() << "accepted " << row.text;
    } catch (const ProcessTableError& e) {
      EXPECT_NE(std::string(e.what()).find(row.error), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file().string()), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aquapool::agent
