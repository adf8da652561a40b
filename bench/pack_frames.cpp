// pack_frames CORPUS_DIR OUT: packs every frame of CORPUS_DIR/index.json with
// its side file's camera reading into one file (format: bench/frame_pack.hpp),
// for the wall/line cycle counts and benchmarks, which run under qemu and
// should not spend their time parsing JSON. Host only.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "frame_pack.hpp"
#include "sim/frame_files.hpp"
#include "sim/json.hpp"

namespace {

using namespace turf;

bool read_text(const std::string& path, std::string* text) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  char buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text->append(buf, n);
  std::fclose(f);
  return true;
}

// As the tests turn the side file's reading into the core's formats.
std::int32_t round_scaled(double v, double scale) { return static_cast<std::int32_t>(std::floor(v * scale + 0.5)); }

int fail(const std::string& message) {
  std::fprintf(stderr, "pack_frames: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: pack_frames CORPUS_DIR OUT\n");
    return 2;
  }
  const std::string dir = argv[1], out_path = argv[2];
  std::string text, error;
  if (!read_text(dir + "/index.json", &text)) return fail(dir + "/index.json: cannot open (make corpus)");
  sim::Json index;
  if (!sim::parse_json(text, &index, &error)) return fail(error);
  const sim::Json* frames = index.find("frames");
  if (frames == nullptr || frames->type() != sim::Json::Type::array) return fail(dir + "/index.json: no frames");

  const std::string tmp_path = out_path + ".tmp";
  std::FILE* out = std::fopen(tmp_path.c_str(), "wb");
  if (out == nullptr) return fail(tmp_path + ": cannot write");
  std::uint8_t header[bench::kFramePackHeader];
  for (int i = 0; i < 8; ++i) header[i] = static_cast<std::uint8_t>(bench::kFramePackMagic[i]);
  bench::put_u32(header + 8, static_cast<std::uint32_t>(frames->items().size()));
  bool ok = std::fwrite(header, 1, sizeof header, out) == sizeof header;
  auto frame = std::make_unique<Frame>();
  for (const sim::Json& entry : frames->items()) {
    const sim::Json* name = entry.find("name");
    if (name == nullptr) return fail(dir + "/index.json: a frame without a name");
    const std::string pam = dir + "/" + name->as_string() + ".pam";
    sim::CameraState reading;
    sim::Json side;
    if (!sim::read_frame(pam, frame.get(), &error) ||
        !sim::read_sidecar(sim::sidecar_path(pam), &reading, &side, &error)) {
      return fail(error);
    }
    const sim::Json* camera = side.find("camera");
    const bool thesis = camera != nullptr && camera->as_string() == "thesis";
    const std::int32_t state[bench::kFramePackStateWords] = {
        round_scaled(reading.tilt_deg, 65536.0), round_scaled(reading.pan_deg, 65536.0),
        round_scaled(reading.roll_deg, 65536.0), round_scaled(reading.legs_mm[0], kMmOne),
        round_scaled(reading.legs_mm[1], kMmOne), round_scaled(reading.legs_mm[2], kMmOne),
        thesis ? 1 : 0};
    std::uint8_t bytes[4 * bench::kFramePackStateWords];
    for (std::uint32_t i = 0; i < bench::kFramePackStateWords; ++i) {
      bench::put_u32(bytes + 4 * i, static_cast<std::uint32_t>(state[i]));
    }
    ok = ok && std::fwrite(bytes, 1, sizeof bytes, out) == sizeof bytes &&
         std::fwrite(frame.get(), 1, sizeof(Frame), out) == sizeof(Frame);
  }
  ok = std::fclose(out) == 0 && ok;
  if (!ok || std::rename(tmp_path.c_str(), out_path.c_str()) != 0) return fail(out_path + ": cannot write");
  std::printf("pack_frames: %zu frames -> %s\n", frames->items().size(), out_path.c_str());
  return 0;
}
