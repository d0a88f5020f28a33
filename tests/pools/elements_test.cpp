#include "pools/elements.hpp"

#include <gtest/gtest.h>

#include <functional>

#include "element_fields.hpp"
#include "thrown_by.hpp"

namespace aquapool::pools {
namespace {

using protocol::ErrorCode;
using testing::fields;
using testing::thrown_by;

TEST(ElementsTest, EncodedSizesAreTheFixedSizes) {
  EXPECT_EQ(encode(ProjectorElement{}).size(), kProjectorElementSize);
  EXPECT_EQ(encode(PipeElement{}).size(), kPipeElementSize);
  EXPECT_EQ(encode(SensorElement{}).size(), kSensorElementSize);
  EXPECT_EQ(fixed_element_size(PoolKind::Projector), kProjectorElementSize);
  EXPECT_EQ(fixed_element_size(PoolKind::Pipe), kPipeElementSize);
  EXPECT_EQ(fixed_element_size(PoolKind::Sensor), kSensorElementSize);
  EXPECT_EQ(fixed_element_size(PoolKind::Data), std::nullopt);
}

TEST(ElementsTest, ProjectorRoundTrips) {
  const auto e = testing::sample_projector();
  EXPECT_EQ(fields(decode_projector(encode(e))), fields(e));
}

TEST(ElementsTest, PipeRoundTrips) {
  const auto e = testing::sample_pipe();
  EXPECT_TRUE(testing::same(decode_pipe(encode(e)), e));
}

TEST(ElementsTest, SensorRoundTrips) {
  const auto e = testing::sample_sensor();
  EXPECT_EQ(fields(decode_sensor(encode(e))), fields(e));
}

TEST(ElementsTest, FloatsRoundTrip) {
  const std::vector<float> values = {1.5f, -0.0f, 3e38f, 1e-45f};
  EXPECT_EQ(decode_floats(encode_floats(values)), values);
  EXPECT_TRUE(decode_floats({}).empty());
}

TEST(ElementsTest, WrongSizesAreRejectedNamingTheKind) {
  const Bytes bytes(200);
  const std::span<const std::byte> all(bytes);
  const struct {
    const char* name;
    std::function<void()> decode;
    std::string message;
  } cases[] = {
      {"projector short", [&] { decode_projector(all.first(79)); }, "projector element is 79 bytes, expected 80"},
      {"projector long", [&] { decode_projector(all.first(81)); }, "projector element is 81 bytes, expected 80"},
      {"pipe", [&] { decode_pipe(all.first(0)); }, "pipe element is 0 bytes, expected 108"},
      {"sensor", [&] { decode_sensor(all.first(80)); }, "sensor element is 80 bytes, expected 76"},
      {"floats", [&] { decode_floats(all.first(6)); }, "data element of 6 bytes is not a whole number of floats"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto error = thrown_by(c.decode);
    EXPECT_EQ(error.code(), ErrorCode::WrongElementSize);
    EXPECT_EQ(error.what(), "wrong_element_size: " + c.message);
  }
}

TEST(ElementsTest, PipeWithImpossibleValuesIsRejected) {
  Bytes too_many = encode(PipeElement{});
  too_many[8] = std::byte{5};  // channel_count
  auto error = thrown_by([&] { decode_pipe(too_many); });
  EXPECT_EQ(error.code(), ErrorCode::InvalidArgument);
  EXPECT_STREQ(error.what(), "invalid_argument: pipe element has 5 channels, at most 4");

  Bytes bad_eye = encode(PipeElement{});
  bad_eye[12 + 16] = std::byte{3};  // the first channel's eye
  error = thrown_by([&] { decode_pipe(bad_eye); });
  EXPECT_EQ(error.code(), ErrorCode::InvalidArgument);
  EXPECT_STREQ(error.what(), "invalid_argument: channel eye 3 is not 0..2");
}

TEST(ElementsTest, KindNamesRoundTrip) {
  for (auto kind : {PoolKind::Projector, PoolKind::Pipe, PoolKind::Sensor, PoolKind::Data}) {
    EXPECT_EQ(kind_from_name(kind_name(kind)), kind);
  }
  EXPECT_EQ(kind_name(PoolKind::Sensor), "sensor");
  EXPECT_EQ(kind_from_name("Projector"), std::nullopt);
  EXPECT_EQ(kind_from_name(""), std::nullopt);
}

}  // namespace
}  // namespace aquapool::pools
