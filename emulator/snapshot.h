// snapshot.h — the machine's CPU state as text: what the console's `save FILE` writes
// and `restore FILE` reads (docs/CONSOLE.md §save).
//
//   std::string s = save_state(cpu);     // "SDS920-STATE 1\nCONFIG model=920 ...\n..."
//   Cpu other;
//   restore_state(s, "run.sav", other);  // "" on success: other equals cpu
//
// What is saved: the CPU's configuration (every CpuConfig field), the installed memory
// size, the registers A B X P OV, the four breakpoint switches, the clock (cycles,
// instructions, cycles waited at W-buffer instructions) and every non-zero word of core
// memory. Not saved: the devices (the W buffer, files attached), console breakpoints,
// the instruction history and the interrupt-enable flag (no priority interrupts are
// modelled).
//
// Format, one record a line:
//   SDS920-STATE 1
//   CONFIG model=920 cycle_us=8 ... (key=value, every CpuConfig field)
//   MEMORY 8192
//   REGISTERS 00000024 00000000 00000000 00102 0     A B X P OV, octal
//   SWITCHES 0 1 0 0                                 breakpoint switches 1-4
//   CLOCK 1234 567 89                                cycles instructions waited, decimal
//   BLOCK 00100 3                                    octal address, decimal count
//   07600200 05500201 00000000                       the words, octal, 8 a line
//   END
#pragma once

#include <string>
#include <string_view>

#include "emulator/cpu.h"

namespace sds {

std::string save_state(const Cpu& cpu);
// Replaces the CPU's state with the saved one; returns "" or "name:line: message" (the
// CPU is unchanged when the text is bad).
std::string restore_state(std::string_view text, const std::string& name, Cpu& cpu);

}  // namespace sds
