// The frame file format (docs/formats.md): PAM with TUPLTYPE TURF_YUVC.
#include <cstdint>

#include "turf/frame.hpp"

namespace turf {

namespace {

constexpr char kHeader[] = "P7\nWIDTH 88\nHEIGHT 60\nDEPTH 4\nMAXVAL 255\nTUPLTYPE TURF_YUVC\nENDHDR\n";
static_assert(sizeof kHeader - 1 == kFramePamHeaderSize, "canonical header size");

struct Cursor {
  const std::uint8_t* data;
  std::uint32_t size;
  std::uint32_t pos;
  bool at_end() const { return pos >= size; }
  std::uint8_t peek() const { return data[pos]; }
};

bool is_space(std::uint8_t c) { return c == ' ' || c == '\t' || c == '\r'; }

// Compares the word at the cursor (up to a space or newline) with `word`.
bool word_is(const Cursor& c, std::uint32_t start, std::uint32_t end, const char* word) {
  std::uint32_t i = start;
  for (; i < end && *word != '\0'; ++i, ++word) {
    if (c.data[i] != static_cast<std::uint8_t>(*word)) return false;
  }
  return i == end && *word == '\0';
}

Status fail(FrameParseError* error, Status s, const char* what, std::uint32_t offset, std::int32_t value = 0) {
  if (error != nullptr) *error = FrameParseError{what, offset, value};
  return s;
}

// One header field: its name, the value the format requires, and the status
// a different value gets.
struct Field {
  const char* name;
  std::int32_t required;
  Status mismatch;
  const char* wrong;
  const char* twice;
  const char* missing;
};
constexpr Field kFields[] = {
    {"WIDTH", kImageWidth, Status::wrong_frame_size, "WIDTH must be 88", "WIDTH given twice", "header lacks WIDTH"},
    {"HEIGHT", kImageHeight, Status::wrong_frame_size, "HEIGHT must be 60", "HEIGHT given twice",
     "header lacks HEIGHT"},
    {"DEPTH", 4, Status::wrong_frame_size, "DEPTH must be 4", "DEPTH given twice", "header lacks DEPTH"},
    {"MAXVAL", 255, Status::bad_frame_header, "MAXVAL must be 255", "MAXVAL given twice", "header lacks MAXVAL"},
};
constexpr int kFieldCount = 4;

}  // namespace

Status parse_frame_pam(const std::uint8_t* data, std::uint32_t size, Frame* out, FrameParseError* error) noexcept {
  if (data == nullptr || out == nullptr) return Status::invalid_argument;
  if (size < 3 || data[0] != 'P' || data[1] != '7' || data[2] != '\n') {
    return fail(error, Status::bad_frame_header, "not a PAM file: it must start with \"P7\" and a newline", 0);
  }
  Cursor c{data, size, 3};
  bool seen[kFieldCount] = {false, false, false, false};
  bool seen_tupltype = false;
  for (;;) {
    if (c.at_end()) return fail(error, Status::bad_frame_header, "header has no ENDHDR line", c.pos);
    const std::uint32_t line = c.pos;
    while (!c.at_end() && is_space(c.peek())) ++c.pos;
    if (!c.at_end() && c.peek() == '#') {  // comment
      while (!c.at_end() && c.peek() != '\n') ++c.pos;
      if (!c.at_end()) ++c.pos;
      continue;
    }
    const std::uint32_t key = c.pos;
    while (!c.at_end() && !is_space(c.peek()) && c.peek() != '\n') ++c.pos;
    const std::uint32_t key_end = c.pos;
    while (!c.at_end() && is_space(c.peek())) ++c.pos;
    const std::uint32_t value = c.pos;
    while (!c.at_end() && c.peek() != '\n') ++c.pos;
    if (c.at_end()) return fail(error, Status::bad_frame_header, "header line without a newline", line);
    std::uint32_t value_end = c.pos;
    while (value_end > value && is_space(data[value_end - 1])) --value_end;
    ++c.pos;  // the newline

    if (key == key_end) continue;  // blank line
    if (word_is(c, key, key_end, "ENDHDR")) break;
    if (word_is(c, key, key_end, "TUPLTYPE")) {
      if (seen_tupltype) return fail(error, Status::bad_frame_header, "TUPLTYPE given twice", line);
      if (!word_is(c, value, value_end, "TURF_YUVC")) {
        return fail(error, Status::bad_frame_header, "TUPLTYPE must be TURF_YUVC", value);
      }
      seen_tupltype = true;
      continue;
    }
    int f = 0;
    while (f < kFieldCount && !word_is(c, key, key_end, kFields[f].name)) ++f;
    if (f == kFieldCount) return fail(error, Status::bad_frame_header, "unknown header line", line);
    if (seen[f]) return fail(error, Status::bad_frame_header, kFields[f].twice, line);
    std::int32_t number = 0;
    if (value == value_end || value_end - value > 9) {
      return fail(error, Status::bad_frame_header, "header value is not a number", value);
    }
    for (std::uint32_t i = value; i < value_end; ++i) {
      if (data[i] < '0' || data[i] > '9') return fail(error, Status::bad_frame_header, "header value is not a number", i);
      number = number * 10 + (data[i] - '0');
    }
    if (number != kFields[f].required) return fail(error, kFields[f].mismatch, kFields[f].wrong, value, number);
    seen[f] = true;
  }
  for (int f = 0; f < kFieldCount; ++f) {
    if (!seen[f]) return fail(error, Status::bad_frame_header, kFields[f].missing, c.pos);
  }
  if (!seen_tupltype) return fail(error, Status::bad_frame_header, "header lacks TUPLTYPE", c.pos);

  const std::uint32_t present = size - c.pos;
  if (present < kFramePamDataSize) {
    return fail(error, Status::truncated_frame, "pixel data truncated", c.pos, static_cast<std::int32_t>(present));
  }
  if (present > kFramePamDataSize) {
    return fail(error, Status::wrong_frame_size, "bytes after the pixel data", c.pos + kFramePamDataSize,
                static_cast<std::int32_t>(present - kFramePamDataSize));
  }
  const std::uint8_t* p = data + c.pos;
  for (int row = 0; row < kImageHeight; ++row) {
    for (int col = 0; col < kImageWidth; ++col, p += 4) {
      out->y[row][col] = p[0];
      out->u[row][col] = p[1];
      out->v[row][col] = p[2];
      out->c[row][col] = p[3];
    }
  }
  return Status::ok;
}

Status write_frame_pam(const Frame& frame, std::uint8_t* buffer, std::uint32_t capacity) noexcept {
  if (buffer == nullptr || capacity < kFramePamSize) return Status::invalid_argument;
  for (std::uint32_t i = 0; i < kFramePamHeaderSize; ++i) buffer[i] = static_cast<std::uint8_t>(kHeader[i]);
  std::uint8_t* p = buffer + kFramePamHeaderSize;
  for (int row = 0; row < kImageHeight; ++row) {
    for (int col = 0; col < kImageWidth; ++col, p += 4) {
      p[0] = frame.y[row][col];
      p[1] = frame.u[row][col];
      p[2] = frame.v[row][col];
      p[3] = frame.c[row][col];
    }
  }
  return Status::ok;
}

}  // namespace turf
