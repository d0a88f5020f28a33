#include "pools/element_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "element_fields.hpp"
#include "thrown_by.hpp"

namespace aquapool::pools {
namespace {

using nlohmann::json;
using protocol::ErrorCode;
using testing::fields;
using testing::thrown_by;

Bytes zeros(std::size_t n) { return Bytes(n, std::byte{0}); }

TEST(ElementJsonTest, ProjectorRoundTrips) {
  const auto e = testing::sample_projector();
  const json j = element_to_json(PoolKind::Projector, encode(e));
  EXPECT_EQ(j.at("near").get<float>(), e.near_plane);
  EXPECT_EQ(j.at("sensor").get<int>(), 3);
  const Bytes back = element_from_json(PoolKind::Projector, j, zeros(kProjectorElementSize));
  EXPECT_EQ(fields(decode_projector(back)), fields(e));
}

TEST(ElementJsonTest, PipeRoundTrips) {
  const auto e = testing::sample_pipe();
  const json j = element_to_json(PoolKind::Pipe, encode(e));
  ASSERT_EQ(j.at("channels").size(), 2u);
  EXPECT_EQ(j.at("channels")[1].at("eye"), "right");
  EXPECT_EQ(j.at("channels")[1].at("viewport"), json::parse("[960, 0, 960, 1080]"));
  const Bytes back = element_from_json(PoolKind::Pipe, j, zeros(kPipeElementSize));
  EXPECT_TRUE(testing::same(decode_pipe(back), e));
}

TEST(ElementJsonTest, SensorRoundTrips) {
  const auto e = testing::sample_sensor();
  const json j = element_to_json(PoolKind::Sensor, encode(e));
  EXPECT_EQ(j.at("timestamp_ns").get<std::int64_t>(), e.timestamp_ns);
  const Bytes back = element_from_json(PoolKind::Sensor, j, zeros(kSensorElementSize));
  EXPECT_EQ(fields(decode_sensor(back)), fields(e));
}

TEST(ElementJsonTest, DataRoundTrips) {
  const std::vector<float> values = {1, -2.5f, 0, 1e-3f};
  const json j = element_to_json(PoolKind::Data, encode_floats(values));
  EXPECT_EQ(j, json(values));
  EXPECT_EQ(decode_floats(element_from_json(PoolKind::Data, j, zeros(16))), values);
}

TEST(ElementJsonTest, AbsentFieldsKeepTheBaseValues) {
  const auto base = testing::sample_projector();
  const Bytes out = element_from_json(PoolKind::Projector, json::parse(R"({"eye": [9, 8, 7]})"), encode(base));
  auto expected = base;
  expected.eye = {9, 8, 7};
  EXPECT_EQ(fields(decode_projector(out)), fields(expected));

  const auto pipe = decode_pipe(element_from_json(PoolKind::Pipe, json::parse(R"({"width": 640})"), encode(testing::sample_pipe())));
  EXPECT_EQ(pipe.width, 640u);
  EXPECT_EQ(pipe.channel_count, 2u);
  EXPECT_EQ(pipe.channels[1].eye, Eye::Right);
}

TEST(ElementJsonTest, BadFieldsAreNamed) {
  const struct {
    const char* name;
    PoolKind kind;
    json input;
    ErrorCode code;
    std::string message;
  } cases[] = {
      {"short vector", PoolKind::Projector, json::parse(R"({"eye": [1, 2]})"), ErrorCode::InvalidArgument,
       "field 'eye' must be an array of 3 numbers"},
      {"vector not an array", PoolKind::Projector, json::parse(R"({"lower_left": 1})"), ErrorCode::InvalidArgument,
       "field 'lower_left' must be an array of 3 numbers"},
      {"string in a vector", PoolKind::Projector, json::parse(R"({"upper_left": [1, "2", 3]})"),
       ErrorCode::InvalidArgument, "field 'upper_left' must be a number, got \"2\""},
      {"string for a number", PoolKind::Projector, json::parse(R"({"near": "close"})"), ErrorCode::InvalidArgument,
       "field 'near' must be a number, got \"close\""},
      {"not finite", PoolKind::Projector, json{{"far", std::nan("")}}, ErrorCode::InvalidArgument,
       "field 'far' must be finite"},
      {"fraction for an integer", PoolKind::Projector, json::parse(R"({"sensor": 1.5})"),
       ErrorCode::InvalidArgument, "field 'sensor' must be an integer, got 1.5"},
      {"projector not an object", PoolKind::Projector, json::parse("[1]"), ErrorCode::InvalidArgument,
       "projector element must be a JSON object"},
      {"too many channels", PoolKind::Pipe, json::parse(R"({"channels": [{}, {}, {}, {}, {}]})"),
       ErrorCode::InvalidArgument, "field 'channels' must be an array of at most 4 channels"},
      {"channel not an object", PoolKind::Pipe, json::parse(R"({"channels": [{}, 3]})"),
       ErrorCode::InvalidArgument, "field 'channels[1]' must be an object"},
      {"short viewport", PoolKind::Pipe, json::parse(R"({"channels": [{"viewport": [0, 0, 10]}]})"),
       ErrorCode::InvalidArgument, "field 'channels[0].viewport' must be [x, y, width, height]"},
      {"negative viewport", PoolKind::Pipe, json::parse(R"({"channels": [{"viewport": [0, -1, 10, 10]}]})"),
       ErrorCode::InvalidArgument, "field 'channels[0].viewport' must hold non-negative integers"},
      {"unknown eye", PoolKind::Pipe, json::parse(R"({"channels": [{"eye": "centre"}]})"),
       ErrorCode::InvalidArgument, "field 'channels[0].eye' must be \"mono\", \"left\" or \"right\", got \"centre\""},
      {"string for a width", PoolKind::Pipe, json::parse(R"({"width": "wide"})"), ErrorCode::InvalidArgument,
       "field 'width' must be an integer, got \"wide\""},
      {"short quaternion", PoolKind::Sensor, json::parse(R"({"orientation": [0, 0, 1]})"),
       ErrorCode::InvalidArgument, "field 'orientation' must be an array of 4 numbers"},
      {"sensor not an object", PoolKind::Sensor, json("x"), ErrorCode::InvalidArgument,
       "sensor element must be a JSON object"},
      {"data not an array", PoolKind::Data, json::parse("{}"), ErrorCode::InvalidArgument,
       "data element must be a JSON array of numbers"},
      {"data of the wrong length", PoolKind::Data, json::parse("[1, 2, 3]"), ErrorCode::WrongElementSize,
       "data element takes 4 floats, got 3"},
      {"data with a string", PoolKind::Data, json::parse(R"([1, "2", 3, 4])"), ErrorCode::InvalidArgument,
       "field '[1]' must be a number, got \"2\""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::uint32_t size = fixed_element_size(c.kind).value_or(16);
    const auto error = thrown_by([&] { element_from_json(c.kind, c.input, zeros(size)); });
    EXPECT_EQ(error.code(), c.code) << protocol::error_code_name(error.code());
    EXPECT_EQ(error.what(), std::string(protocol::error_code_name(c.code)) + ": " + c.message);
  }
}

TEST(ElementJsonTest, BaseOfTheWrongSizeIsRejected) {
  const auto error = thrown_by([] { element_from_json(PoolKind::Sensor, json::object(), zeros(8)); });
  EXPECT_EQ(error.code(), ErrorCode::WrongElementSize);
  EXPECT_STREQ(error.what(), "wrong_element_size: sensor element is 8 bytes, expected 76");
}

}  // namespace
}  // namespace aquapool::pools
