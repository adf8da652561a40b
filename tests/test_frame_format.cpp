// The frame file format (docs/formats.md): round trips, and every kind of
// malformed file rejected with a message that says what is wrong.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "host/frame_files.hpp"
#include "turf/frame.hpp"

namespace turf {
namespace {

// A file of this process's own in the working directory: the suites of
// several builds run at once (toolchain/run-tests).
std::string scratch(const std::string& stem, const std::string& extension) {
  return stem + "_" + std::to_string(::getpid()) + extension;
}


Frame pattern() {
  Frame f{};
  for (int r = 0; r < kImageHeight; ++r) {
    for (int c = 0; c < kImageWidth; ++c) {
      f.y[r][c] = static_cast<std::uint8_t>(r * 3 + c);
      f.u[r][c] = static_cast<std::uint8_t>(255 - c);
      f.v[r][c] = static_cast<std::uint8_t>(r + 100);
      f.c[r][c] = static_cast<std::uint8_t>(1u << ((r + c) % 8));
    }
  }
  return f;
}

std::vector<std::uint8_t> encode(const Frame& f) {
  std::vector<std::uint8_t> bytes(kFramePamSize);
  EXPECT_EQ(write_frame_pam(f, bytes.data(), kFramePamSize), Status::ok);
  return bytes;
}

std::vector<std::uint8_t> with_header(const std::string& header, std::size_t data_bytes = kFramePamDataSize) {
  std::vector<std::uint8_t> bytes(header.begin(), header.end());
  bytes.resize(header.size() + data_bytes, 7);
  return bytes;
}

const std::string kGood = "P7\nWIDTH 88\nHEIGHT 60\nDEPTH 4\nMAXVAL 255\nTUPLTYPE TURF_YUVC\nENDHDR\n";

TEST(FrameFormat, RoundTripInMemory) {
  const Frame f = pattern();
  const std::vector<std::uint8_t> bytes = encode(f);
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + kFramePamHeaderSize), kGood);
  EXPECT_EQ(bytes[kFramePamHeaderSize + 4 * 5 + 3], f.c[0][5]) << "pixels are Y, U, V, C, row-major";
  Frame back{};
  ASSERT_EQ(parse_frame_pam(bytes.data(), kFramePamSize, &back, nullptr), Status::ok);
  EXPECT_EQ(std::memcmp(&f, &back, sizeof f), 0);
}

TEST(FrameFormat, HeaderMayBeReorderedAndCommented) {
  const std::string header = "P7\n# a comment\nTUPLTYPE TURF_YUVC\nDEPTH 4\n\nHEIGHT 60\n  WIDTH 88  \nMAXVAL 255\nENDHDR\n";
  std::vector<std::uint8_t> bytes = with_header(header);
  Frame f{};
  EXPECT_EQ(parse_frame_pam(bytes.data(), static_cast<std::uint32_t>(bytes.size()), &f, nullptr), Status::ok);
  EXPECT_EQ(f.y[59][87], 7);
}

TEST(FrameFormat, RoundTripThroughFiles) {
  const std::string path = scratch("turf_test_frame", ".pam");
  const Frame f = pattern();
  std::string error;
  ASSERT_TRUE(host::write_frame(path, f, &error)) << error;
  Frame back{};
  ASSERT_TRUE(host::read_frame(path, &back, &error)) << error;
  EXPECT_EQ(std::memcmp(&f, &back, sizeof f), 0);
  const host::Json side = {{"tilt_deg", -12.5}, {"pan_deg", 30}, {"roll_deg", 0}, {"legs_mm", {80, 75, 125}}};
  ASSERT_TRUE(host::write_sidecar(host::sidecar_path(path), side, &error)) << error;
  host::CameraState state;
  host::Json all;
  ASSERT_TRUE(host::read_sidecar(host::sidecar_path(path), &state, &all, &error)) << error;
  EXPECT_EQ(state.tilt_deg, -12.5);
  EXPECT_EQ(state.legs_mm[2], 125);
  EXPECT_EQ(host::dump_json(all), host::dump_json(side));
  std::remove(path.c_str());
  std::remove(host::sidecar_path(path).c_str());
}

struct Malformed {
  const char* name;
  std::vector<std::uint8_t> bytes;
  Status status;
  const char* message;
};

TEST(FrameFormat, MalformedFramesAreRejectedWithAReason) {
  const auto replace = [](std::string s, const std::string& from, const std::string& to) {
    return s.replace(s.find(from), from.size(), to);
  };
  const Malformed cases[] = {
      {"not a PAM file", with_header("P6\n88 60\n255\n"), Status::bad_frame_header, "must start with \"P7\""},
      {"no ENDHDR", with_header("P7\nWIDTH 88\nHEIGHT 60\n", 0), Status::bad_frame_header, "no ENDHDR"},
      {"width", with_header(replace(kGood, "WIDTH 88", "WIDTH 90")), Status::wrong_frame_size, "WIDTH must be 88"},
      {"height", with_header(replace(kGood, "HEIGHT 60", "HEIGHT 61")), Status::wrong_frame_size, "HEIGHT must be 60"},
      {"depth", with_header(replace(kGood, "DEPTH 4", "DEPTH 3")), Status::wrong_frame_size, "DEPTH must be 4"},
      {"maxval", with_header(replace(kGood, "MAXVAL 255", "MAXVAL 65535")), Status::bad_frame_header,
       "MAXVAL must be 255"},
      {"tupltype", with_header(replace(kGood, "TURF_YUVC", "RGB")), Status::bad_frame_header, "TUPLTYPE must be"},
      {"twice", with_header(replace(kGood, "DEPTH 4\n", "DEPTH 4\nDEPTH 4\n")), Status::bad_frame_header,
       "DEPTH given twice"},
      {"unknown line", with_header(replace(kGood, "ENDHDR", "COLOR 1\nENDHDR")), Status::bad_frame_header,
       "unknown header line"},
      {"missing field", with_header(replace(kGood, "MAXVAL 255\n", "")), Status::bad_frame_header,
       "header lacks MAXVAL"},
      {"not a number", with_header(replace(kGood, "WIDTH 88", "WIDTH eighty")), Status::bad_frame_header,
       "not a number"},
      {"truncated", with_header(kGood, kFramePamDataSize - 5), Status::truncated_frame, "truncated"},
      {"trailing", with_header(kGood, kFramePamDataSize + 1), Status::wrong_frame_size, "bytes after the pixel data"},
      {"empty", {}, Status::bad_frame_header, "must start with"},
  };
  for (const Malformed& m : cases) {
    Frame f = pattern();
    const Frame before = f;
    FrameParseError e{"", 0, 0};
    const std::uint8_t dummy = 0;
    const std::uint8_t* data = m.bytes.empty() ? &dummy : m.bytes.data();
    EXPECT_EQ(parse_frame_pam(data, static_cast<std::uint32_t>(m.bytes.size()), &f, &e), m.status) << m.name;
    EXPECT_NE(std::strstr(e.what, m.message), nullptr) << m.name << ": " << e.what;
    EXPECT_EQ(std::memcmp(&f, &before, sizeof f), 0) << m.name << ": the frame must be left alone";
  }
  Frame f{};
  EXPECT_EQ(parse_frame_pam(nullptr, 10, &f, nullptr), Status::invalid_argument);
  std::uint8_t small[10];
  EXPECT_EQ(write_frame_pam(f, small, sizeof small), Status::invalid_argument);
}

TEST(FrameFormat, FileMessagesSayWhatIsWrong) {
  const std::string path = scratch("turf_test_bad", ".pam");
  {
    std::ofstream out(path, std::ios::binary);
    const std::string s = kGood + std::string(100, 'x');
    out.write(s.data(), static_cast<std::streamsize>(s.size()));
  }
  Frame f{};
  std::string error;
  EXPECT_FALSE(host::read_frame(path, &f, &error));
  EXPECT_NE(error.find("truncated_frame: pixel data truncated (100 of 21120 bytes after the header)"), std::string::npos)
      << error;
  EXPECT_FALSE(host::read_frame("no/such/file.pam", &f, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
  std::remove(path.c_str());
}

TEST(FrameFormat, BadSideFilesAreRejectedWithAReason) {
  const std::string path = scratch("turf_test_side", ".json");
  const std::pair<const char*, const char*> cases[] = {
      {"{\"tilt_deg\": 1, \"pan_deg\": 2,, }", "bad JSON: line 1, column 30: syntax error while parsing object key"},
      {"{\"tilt_deg\": 1,\n \"pan_deg\": 2, \"roll_deg\": 3, \"legs_mm\": [1, 2, 3]", "bad JSON: line 2, column"},
      {"[1, 2]", "must be a JSON object"},
      {"{\"pan_deg\": 2, \"roll_deg\": 3, \"legs_mm\": [1, 2, 3]}", "\"tilt_deg\" must be a number"},
      {"{\"tilt_deg\": \"up\", \"pan_deg\": 2, \"roll_deg\": 3, \"legs_mm\": [1, 2, 3]}", "\"tilt_deg\" must be a number"},
      {"{\"tilt_deg\": 1, \"pan_deg\": 2, \"roll_deg\": 3, \"legs_mm\": [1, 2]}", "\"legs_mm\" must be an array of 3"},
      {"{\"tilt_deg\": 1, \"pan_deg\": 2, \"roll_deg\": 3, \"legs_mm\": [1, 2, 3], \"truth\": 5}", "\"truth\" must be an object"},
      {"{\"tilt_deg\": 1, \"tilt_deg\": 2}", "bad JSON: line 1, column 27: duplicate key \"tilt_deg\""},
      {"{\"tilt_deg\": 1e999}", "number overflow"},
      {"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]",
       "nesting too deep"},
  };
  for (const auto& c : cases) {
    {
      std::ofstream out(path);
      out << c.first;
    }
    host::CameraState state;
    std::string error;
    EXPECT_FALSE(host::read_sidecar(path, &state, nullptr, &error)) << c.first;
    EXPECT_NE(error.find(c.second), std::string::npos) << error;
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace turf
