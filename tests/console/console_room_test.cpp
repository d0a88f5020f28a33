#include "console/console_room.hpp"

#include <gtest/gtest.h>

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

json wall_tile(double x, double y) {
  return {{"lower_left", {x, y, 0}}, {"lower_right", {x + 1, y, 0}}, {"upper_left", {x, y + 1, 0}}};
}

json pipe(int projector) { return {{"width", 40}, {"height", 30}, {"channels", {{{"projector", projector}}}}}; }

TEST(ConsoleRoomTest, AWallIsItsGridSeenFromTheFront) {
  // Three by two tiles, listed bottom row first.
  json config = {{"displays", {"a", "b", "c", "d", "e", "f"}}, {"pipes", json::array()}, {"projectors", json::array()}};
  for (int i = 0; i < 6; ++i) {
    config["pipes"].push_back(pipe(i));
    config["projectors"].push_back(wall_tile(i % 3, i / 3));
  }
  const auto room = parse_console_room(config, "wall.json");
  EXPECT_FALSE(room.plan_view);
  EXPECT_EQ(room.columns, 3u);
  EXPECT_EQ(room.rows, 2u);
  EXPECT_EQ(room.displays[0].place.column, 0u);
  EXPECT_EQ(room.displays[0].place.row, 1u);  // the bottom row is below
  EXPECT_EQ(room.displays[5].place.column, 2u);
  EXPECT_EQ(room.displays[5].place.row, 0u);
}

TEST(ConsoleRoomTest, DisplaysWithoutGeometryStandInOneRow) {
  const auto room = parse_console_room({{"displays", {"x", "y", "z"}}}, "row.json");
  EXPECT_EQ(room.columns, 3u);
  EXPECT_EQ(room.rows, 1u);
  EXPECT_EQ(room.displays[2].place.column, 2u);
  EXPECT_EQ(room.displays[2].width, 0u);
}

TEST(ConsoleRoomTest, ABadConfigNamesTheFieldThatIsWrong) {
  const struct {
    json config;
    const char* error;
  } cases[] = {
      {json::array(), "r.json: not a JSON object"},
      {{{"scene", "x"}}, "r.json: 'displays' is missing"},
      {{{"displays", json::array()}}, "r.json: 'displays' must list at least one display name"},
      {{{"displays", {"a", 3}}}, "r.json: 'displays[1]' must be a non-empty name"},
      {{{"displays", {"a", "a"}}}, "r.json: 'displays[1]' repeats the name 'a'"},
      {{{"displays", {"a"}}, {"pipes", {{{"width", 10}}}}}, "r.json: 'pipes[0].height' must be a whole number"},
      {{{"displays", {"a", "b"}}, {"pipes", {pipe(0)}}, {"projectors", {wall_tile(0, 0)}}},
       "r.json: 'pipes[1]' is missing: each display needs a pipe"},
      {{{"displays", {"a"}}, {"pipes", {pipe(4)}}, {"projectors", {wall_tile(0, 0)}}},
       "r.json: 'pipes[0].channels[0].projector' must name one of the 1 projectors"},
      {{{"displays", {"a"}}, {"pipes", {pipe(0)}}, {"projectors", {{{"lower_left", {0, 0}}}}}},
       "r.json: 'projectors[0].lower_left' must be three numbers"},
  };
  for (const auto& c : cases) {
    try {
      parse_console_room(c.config, "r.json");
      ADD_FAILURE() << "accepted " << c.config.dump();
    } catch (const RoomConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(c.error, 0), 0u) << e.what() << "\n wanted " << c.error;
    }
  }
}

}  // namespace
}  // namespace aquapool::console
