#include "console/console_room.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include "tests/console/wall_room.hpp"

namespace aquapool::console {
namespace {

using nlohmann::json;

TEST(ConsoleRoomTest, TheAquaRoomIsSeenFromAboveWithTheTableInTheMiddle) {
  const auto room = load_console_room(AQUAPOOL_SOURCE_DIR "/deploy/aqua-room.json");
  EXPECT_TRUE(room.plan_view);
  EXPECT_EQ(room.columns, 3u);
  EXPECT_EQ(room.rows, 3u);
  const struct {
    const char* name;
    std::uint32_t column, row, width;
  } expected[] = {{"table", 1, 1, 800}, {"corner-1", 2, 2, 1600}, {"corner-2", 0, 2, 1600},
                  {"corner-3", 0, 0, 1600}, {"corner-4", 2, 0, 1600}};
  ASSERT_EQ(room.displays.size(), std::size(expected));
  for (std::size_t i = 0; i < room.displays.size(); ++i) {
    const auto& d = room.displays[i];
    EXPECT_EQ(d.name, expected[i].name);
    EXPECT_EQ(d.place.column, expected[i].column) << d.name;
    EXPECT_EQ(d.place.row, expected[i].row) << d.name;
    EXPECT_EQ(d.width, expected[i].width) << d.name;
    EXPECT_EQ(d.height, 600u) << d.name;
  }
}

// Three by two tiles, listed bottom row first.
json wall_room() { return test::wall_room({"a", "b", "c", "d", "e", "f"}, 3, 40, 30); }

TEST(ConsoleRoomTest, AWallIsItsGridSeenFromTheFront) {
  const auto room = layout_console_room(room::parse_room_config(wall_room(), "/nowhere"));
  EXPECT_FALSE(room.plan_view);
  EXPECT_EQ(room.columns, 3u);
  EXPECT_EQ(room.rows, 2u);
  EXPECT_EQ(room.displays[0].place.column, 0u);
  EXPECT_EQ(room.displays[0].place.row, 1u);  // the bottom row is below
  EXPECT_EQ(room.displays[5].place.column, 2u);
  EXPECT_EQ(room.displays[5].place.row, 0u);
  EXPECT_EQ(room.displays[5].width, 40u);
  EXPECT_EQ(room.displays[5].height, 30u);
}

// The console reads a room as `room up` and `room check` do: what they refuse, it
// refuses, with their message, and it keeps the file as written for /api/room.
class ConsoleRoomFileTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const json& room) {
    const auto path = folder_ / ("room-" + std::to_string(written_++) + ".json");
    std::ofstream(path) << room.dump();
    return path;
  }
  ~ConsoleRoomFileTest() override { std::filesystem::remove_all(folder_); }

 private:
  std::filesystem::path folder_ = [] {
    auto folder = std::filesystem::temp_directory_path() / ("aquapool-console-room-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    return folder;
  }();
  int written_ = 0;
};

TEST_F(ConsoleRoomFileTest, TheFileAsWrittenIsKeptBesideTheLayout) {
  const auto room = load_console_room(write(wall_room()));
  EXPECT_EQ(room.config, wall_room());
  EXPECT_EQ(room.displays.size(), 6u);
}

TEST_F(ConsoleRoomFileTest, ABadRoomIsRefusedWithTheRoomParsersMessage) {
  const struct {
    const char* what;
    std::function<void(json&)> spoil;
    const char* error;
  } cases[] = {
      {"an unknown field", [](json& r) { r["displayz"] = json::array(); }, "displayz"},
      {"a display without a pipe", [](json& r) { r["displays"].push_back("g"); }, "displays[6]: no pipe element 6"},
      {"a projector out of range", [](json& r) { r["pipes"][0]["channels"][0]["projector"] = 9; },
       "pipes[0].channels[0].projector"},
      {"collinear corners", [](json& r) { r["projectors"][0]["upper_left"] = {2, 0, 0}; }, "projectors[0]"},
  };
  for (const auto& c : cases) {
    auto room = wall_room();
    c.spoil(room);
    const auto path = write(room);
    try {
      load_console_room(path);
      ADD_FAILURE() << c.what << ": accepted";
    } catch (const room::RoomConfigError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << c.what << ": " << message;
      EXPECT_NE(message.find(c.error), std::string::npos) << c.what << ": " << message;
    }
  }
}

}  // namespace
}  // namespace aquapool::console
