// What the cycle counter's files share (toolchain/cyclecount.cpp: its usage
// and cycle model): the program's instructions decoded from objdump
// (cyclecount_program.cpp) and the replay of qemu's trace through them
// (cyclecount_trace.cpp).
#ifndef TURF_TOOLCHAIN_CYCLECOUNT_HPP
#define TURF_TOOLCHAIN_CYCLECOUNT_HPP

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace cyclecount {

constexpr int kNoReg = -1;

struct Insn {
  std::string mnemonic;
  int cycles = 1;
  int dest = kNoReg;         // register written (loads: for the interlock)
  std::uint64_t reads = 0;   // bit r: register r read
  bool load = false;
  bool call = false;         // jal, jalr
  bool cond_call = false;    // bltzal/bgezal(l): a call when taken
  std::uint32_t target = 0;  // branch target of a conditional call
  bool ret = false;          // jr ra
  bool vr4300 = true;
};

struct Symbol {
  std::uint32_t start = 0;
  std::uint32_t end = 0;
  std::string name;
};

struct Program {
  std::unordered_map<std::uint32_t, Insn> insns;
  std::vector<Symbol> symbols;  // sorted by start
};

bool starts_with(const std::string& s, const char* p);
bool parse_hex(const std::string& s, std::uint32_t* out);

// One instruction (objdump -M no-aliases spelling): its cost, the registers
// it reads and writes, whether it calls or returns, whether the VR4300 has it.
Insn decode(const std::string& mnemonic, const std::string& operands);

// DUMP's instructions and symbols (each symbol ending where the next begins).
// False when it cannot be read.
bool load_objdump(const std::string& path, Program* prog);

// One measured function: its calls so far and the one in progress.
struct Measure {
  std::string query;
  Symbol symbol;
  bool active = false;
  int start_depth = 0;
  std::uint64_t cur_insns = 0, cur_cycles = 0;
  std::uint64_t cur_foreign = 0;
  std::vector<std::uint64_t> insns_per_call, cycles_per_call, foreign_per_call;
  std::uint64_t load_stalls = 0, latency_cycles = 0;
  std::map<std::string, std::uint64_t> histogram;
  std::map<std::uint32_t, std::uint64_t> forbidden;  // address -> times executed
  std::map<std::string, std::uint64_t> foreign;      // non-VR4300 mnemonic -> times executed
};

// Replays the qemu log `in` (-d in_asm,exec,nochain) through the program,
// counting every call of each measure's function (foreign_cost: see
// --allow-non-vr4300; 0: the VR4300's cost table alone). 0, or 2 with a
// message when the log lacks what it needs.
int replay_trace(std::istream& in, const Program& prog, int foreign_cost, std::vector<Measure>* measures);

}  // namespace cyclecount

#endif  // TURF_TOOLCHAIN_CYCLECOUNT_HPP
