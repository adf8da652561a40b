// pack_frames CORPUS_DIR OUT: packs every frame of CORPUS_DIR/index.json with
// its side file's camera reading into one file (format: bench/frame_pack.hpp),
// for the wall/line cycle counts and benchmarks, which run under qemu and
// should not spend their time parsing JSON. Host only.
#include <cstdio>
#include <memory>
#include <string>

#include "eval/corpus_index.hpp"
#include "eval/frame_input.hpp"
#include "frame_pack.hpp"
#include "host/frame_files.hpp"

namespace {

using namespace turf;

int fail(const std::string& message) {
  std::fprintf(stderr, "pack_frames: %s\n", message.c_str());
  return 1;
}

// The frame's reading as the pack holds it: head angles in q16 degrees, legs
// in 1/16 mm (rounded as the core's inputs are everywhere), the camera model.
bool packed_state(const std::string& pam, std::uint8_t (&bytes)[4 * bench::kFramePackStateWords], std::string* error) {
  host::CameraState reading;
  CameraKind kind = CameraKind::pinhole;
  eval::Failure f;
  if (!eval::frame_camera(pam, eval::CameraOptions{}, eval::CameraSource::reading, &reading, &kind, &f)) {
    *error = f.error;
    return false;
  }
  std::int32_t state[bench::kFramePackStateWords] = {0, 0, 0, 0, 0, 0, kind == CameraKind::thesis ? 1 : 0};
  if (!host::degrees_to_q16(reading.tilt_deg, &state[0]) || !host::degrees_to_q16(reading.pan_deg, &state[1]) ||
      !host::degrees_to_q16(reading.roll_deg, &state[2]) || !host::millimetres_to_q4(reading.legs_mm[0], &state[3]) ||
      !host::millimetres_to_q4(reading.legs_mm[1], &state[4]) ||
      !host::millimetres_to_q4(reading.legs_mm[2], &state[5])) {
    *error = pam + ": a camera state the core's formats cannot hold";
    return false;
  }
  for (std::uint32_t i = 0; i < bench::kFramePackStateWords; ++i) {
    bench::put_u32(bytes + 4 * i, static_cast<std::uint32_t>(state[i]));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pack_frames CORPUS_DIR OUT\n");
    return 2;
  }
  const std::string dir = argv[1], out_path = argv[2];
  eval::CorpusIndex index;
  eval::Failure f;
  if (!eval::read_corpus_index(dir, &index, &f)) return fail(f.error);
  const std::string tmp_path = out_path + ".tmp";
  std::FILE* out = std::fopen(tmp_path.c_str(), "wb");
  if (out == nullptr) return fail(tmp_path + ": cannot write");
  std::uint8_t header[bench::kFramePackHeader];
  for (int i = 0; i < 8; ++i) header[i] = static_cast<std::uint8_t>(bench::kFramePackMagic[i]);
  bench::put_u32(header + 8, static_cast<std::uint32_t>(index.frames.size()));
  bool ok = std::fwrite(header, 1, sizeof header, out) == sizeof header;
  auto frame = std::make_unique<Frame>();
  std::string error;
  for (const eval::CorpusIndex::Entry& entry : index.frames) {
    const std::string pam = index.pam_path(entry.name);
    std::uint8_t bytes[4 * bench::kFramePackStateWords];
    if (!host::read_frame(pam, frame.get(), &error) || !packed_state(pam, bytes, &error)) return fail(error);
    ok = ok && std::fwrite(bytes, 1, sizeof bytes, out) == sizeof bytes &&
         std::fwrite(frame.get(), 1, sizeof(Frame), out) == sizeof(Frame);
  }
  ok = std::fclose(out) == 0 && ok;
  if (!ok || std::rename(tmp_path.c_str(), out_path.c_str()) != 0) return fail(out_path + ": cannot write");
  std::printf("pack_frames: %zu frames -> %s\n", index.frames.size(), out_path.c_str());
  return 0;
}
