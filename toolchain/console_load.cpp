// console_load.cpp — see console_load.h.
#include "toolchain/console_load.h"
#include "emulator/input_file.h"

#include <fstream>
#include <iterator>

namespace sds::loader {

ImageReadResult read_image_file(const std::string& path, std::size_t memory_for_tape) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, path + ": cannot open"};
  std::string data, error;
  if (!read_limited(in, path, kMaxDeckBytes, "memory image or tape", data, error)) return {std::nullopt, error};
  const std::vector<std::uint8_t> bytes(data.begin(), data.end());
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (looks_like_image(text)) return read_image(text, path);
  auto r = read_tape(bytes, path, memory_for_tape);
  if (!r.image && bytes.size() >= 4 && bytes[0] != 0)  // a tape starts with blank leader
    r.error = path + ": neither an image (SDSIMG header) nor a bootstrap paper tape";
  return r;
}

void add_load_command(Console& console) {
  console.add_help("l{oad} <file>", "put an image (.img), a bootstrap tape (.ptp) or a self-loading deck (.cbn) "
                   "into core; P = its start");
  console.add_command("load", [&console](std::vector<std::string> args) -> std::string {
    // The console passes the whole command line; keep only the operands.
    if (!args.empty()) args.erase(args.begin());
    if (args.size() != 1) return "usage: load FILE (an .img image or a bootstrap .ptp tape)";
    Cpu& cpu = console.cpu();
    auto r = read_image_file(args[0], cpu.memory().size());
    if (!r.image) return r.error;
    if (r.image->memory_words > cpu.memory().size())
      return args[0] + ": image needs " + std::to_string(r.image->memory_words) + " words; set cpu " +
             std::to_string(r.image->memory_words / 1024) + "k first";
    const std::size_t mem = cpu.memory().size();
    Image im = *r.image;
    im.memory_words = mem;  // keep the installed size the operator chose
    load_image(im, cpu);
    return "";
  });
}

}  // namespace sds::loader
