// cpu.cpp — libFuzzer: the CPU on random memory, a bounded number of instructions.
// Byte 0: bit 0 the 930 (else the 920), bits 1-2 the memory size (4K..16K), bit 3 the
// whole machine (its W buffer and devices, none attached) instead of a bare CPU (no
// bus: every I/O instruction stops), bit 4 a console breakpoint at the word in A, bit 5 a history buffer.
// Byte 1-2: P. Then A, B, X (3 bytes each) and the memory from address 0, 3 bytes a
// word, repeated cyclically over the whole memory so that any effective address
// (indirect chains, POP and BRM links, EXU chains) finds the fuzzer's words.
#include <sstream>

#include "emulator/cpu.h"
#include "emulator/machine.h"
#include "fuzz/fuzz_util.h"

namespace {

constexpr std::uint64_t kMaxInstructions = 20000;

sds::Word word_at(const std::uint8_t* d) {
  return static_cast<sds::Word>((d[0] << 16) | (d[1] << 8) | d[2]) & sds::kWordMask;
}

void exercise(sds::Cpu& cpu, const std::uint8_t* data, std::size_t size) {
  const std::uint8_t mode = data[0];
  cpu.memory().resize(4096u * (1 + ((mode >> 1) & 3)));
  const std::uint8_t* w = data + 12;
  const std::size_t words = (size - 12) / 3;
  if (words)
    for (std::size_t a = 0; a < cpu.memory().size(); ++a) cpu.memory().write(static_cast<sds::Word>(a), word_at(w + 3 * (a % words)));
  cpu.regs().p = static_cast<sds::Word>((data[1] << 8) | data[2]) & sds::kAddrMask;
  cpu.regs().a = word_at(data + 3);
  cpu.regs().b = word_at(data + 6);
  cpu.regs().x = word_at(data + 9);
  if (mode & 0x20) cpu.set_history(16);
  if (mode & 0x10) cpu.set_breakpoint(cpu.regs().a & sds::kAddrMask, true);
  std::uint64_t left = kMaxInstructions;
  // Run on past halts and stops (a halt is a word like any other to the fuzzer), up to the cap.
  for (int runs = 0; runs < 50 && left > 0; ++runs) {
    const std::uint64_t before = cpu.instructions();
    const sds::Stop s = cpu.run(left);
    const std::uint64_t ran = cpu.instructions() - before;
    left = ran >= left ? 0 : left - ran;
    if (s.reason == sds::StopReason::StepDone) break;
    cpu.regs().p = (cpu.regs().p + 1) & sds::kAddrMask;
  }
  if (mode & 0x20) (void)cpu.history(16);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 12 || size > 3 * 16384 + 12) return -1;
  const sds::CpuConfig cfg = (data[0] & 1) ? sds::CpuConfig::sds930() : sds::CpuConfig::sds920();
  if (data[0] & 8) {
    std::ostringstream out, err;
    sds::Machine m(out, err, cfg);
    exercise(m.cpu(), data, size);
  } else {
    sds::Cpu cpu(cfg);
    exercise(cpu, data, size);
  }
  return 0;
}
