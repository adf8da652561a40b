// The cycle counter's view of the program (toolchain/cyclecount.cpp): the
// VR4300's instruction set and costs, and each instruction of the objdump
// listing decoded.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "cyclecount.hpp"

namespace cyclecount {

namespace {

// ---------------------------------------------------------------- ISA tables

// Every mnemonic (objdump -M no-aliases spelling) of the VR4300: MIPS III
// integer, COP0 and COP1 instructions. Anything else is flagged.
const std::unordered_set<std::string>& vr4300_mnemonics() {
  static const std::unordered_set<std::string> set = {
      // loads and stores
      "lb", "lbu", "lh", "lhu", "lw", "lwu", "lwl", "lwr", "ld", "ldl", "ldr", "ll", "lld",
      "sb", "sh", "sw", "swl", "swr", "sd", "sdl", "sdr", "sc", "scd",
      "lwc1", "ldc1", "swc1", "sdc1",
      // arithmetic, logic, shifts
      "add", "addu", "addi", "addiu", "sub", "subu", "dadd", "daddu", "daddi", "daddiu", "dsub",
      "dsubu", "and", "andi", "or", "ori", "xor", "xori", "nor", "lui", "slt", "sltu", "slti",
      "sltiu", "sll", "srl", "sra", "sllv", "srlv", "srav", "dsll", "dsrl", "dsra", "dsll32",
      // sub/subu/dsub/dsubu from zero, which objdump names so even with -M no-aliases
      "neg", "negu", "dneg", "dnegu",
      "dsrl32", "dsra32", "dsllv", "dsrlv", "dsrav",
      // multiply and divide
      "mult", "multu", "div", "divu", "dmult", "dmultu", "ddiv", "ddivu", "mfhi", "mflo",
      "mthi", "mtlo",
      // jumps and branches
      "j", "jal", "jr", "jalr", "beq", "bne", "blez", "bgtz", "bltz", "bgez", "bltzal",
      "bgezal", "beql", "bnel", "blezl", "bgtzl", "bltzl", "bgezl", "bltzall", "bgezall",
      // traps and system
      "syscall", "break", "sync", "tge", "tgeu", "tlt", "tltu", "teq", "tne", "tgei", "tgeiu",
      "tlti", "tltiu", "teqi", "tnei", "cache", "eret", "tlbr", "tlbwi", "tlbwr", "tlbp",
      "mfc0", "mtc0", "dmfc0", "dmtc0",
      // FPU moves and branches
      "mfc1", "mtc1", "dmfc1", "dmtc1", "cfc1", "ctc1", "bc1f", "bc1t", "bc1fl", "bc1tl",
  };
  return set;
}

// FPU arithmetic: "op.fmt". The VR4300 has formats s and d for arithmetic,
// w and l for conversions.
bool is_vr4300_fpu_op(const std::string& m) {
  static const std::set<std::string> ops = {
      "add", "sub", "mul", "div", "sqrt", "abs", "mov", "neg", "round.l", "round.w",
      "trunc.l", "trunc.w", "ceil.l", "ceil.w", "floor.l", "floor.w", "cvt.s", "cvt.d",
      "cvt.w", "cvt.l"};
  const auto dot = m.rfind('.');
  if (dot == std::string::npos) return false;
  const std::string op = m.substr(0, dot), fmt = m.substr(dot + 1);
  if (op.rfind("c.", 0) == 0) return fmt == "s" || fmt == "d";  // c.cond.fmt
  if (ops.count(op) == 0) return false;
  return fmt == "s" || fmt == "d" || fmt == "w" || fmt == "l";
}

// Cycles of one instruction, before interlocks (tables 3-12 and 7-14).
int base_cycles(const std::string& m) {
  static const std::unordered_map<std::string, int> table = {
      {"mult", 5},    {"multu", 5},   {"div", 37},    {"divu", 37},   {"dmult", 8},
      {"dmultu", 8},  {"ddiv", 69},   {"ddivu", 69},  {"add.s", 3},   {"add.d", 3},
      {"sub.s", 3},   {"sub.d", 3},   {"mul.s", 5},   {"mul.d", 8},   {"div.s", 29},
      {"div.d", 58},  {"sqrt.s", 29}, {"sqrt.d", 58}, {"cvt.s.d", 2}, {"cvt.d.s", 1},
      {"cvt.s.w", 5}, {"cvt.d.w", 5}, {"cvt.s.l", 5}, {"cvt.d.l", 5}, {"cvt.w.s", 5},
      {"cvt.w.d", 5}, {"cvt.l.s", 5}, {"cvt.l.d", 5}, {"trunc.w.s", 5}, {"trunc.w.d", 5},
      {"round.w.s", 5}, {"round.w.d", 5}, {"ceil.w.s", 5}, {"ceil.w.d", 5},
      {"floor.w.s", 5}, {"floor.w.d", 5}};
  const auto it = table.find(m);
  return it == table.end() ? 1 : it->second;
}

// ---------------------------------------------------------------- decoding

int register_index(const std::string& name) {
  static const std::unordered_map<std::string, int> gpr = {
      {"zero", 0}, {"at", 1},  {"v0", 2},  {"v1", 3},  {"a0", 4},  {"a1", 5},  {"a2", 6},
      {"a3", 7},   {"t0", 8},  {"t1", 9},  {"t2", 10}, {"t3", 11}, {"t4", 12}, {"t5", 13},
      {"t6", 14},  {"t7", 15}, {"s0", 16}, {"s1", 17}, {"s2", 18}, {"s3", 19}, {"s4", 20},
      {"s5", 21},  {"s6", 22}, {"s7", 23}, {"t8", 24}, {"t9", 25}, {"k0", 26}, {"k1", 27},
      {"gp", 28},  {"sp", 29}, {"s8", 30}, {"fp", 30}, {"ra", 31}};
  const auto it = gpr.find(name);
  if (it != gpr.end()) return it->second;
  if (name.size() >= 3 && name.compare(0, 2, "$f") == 0) {
    const int f = std::atoi(name.c_str() + 2);
    if (f >= 0 && f < 32) return 32 + f;
  }
  return kNoReg;
}

bool is_load(const std::string& m) {
  static const std::unordered_set<std::string> s = {"lb",  "lbu", "lh", "lhu", "lw",   "lwu",
                                                    "lwl", "lwr", "ld", "ldl", "ldr",  "ll",
                                                    "lld", "lwc1", "ldc1"};
  return s.count(m) != 0;
}

// Instructions whose first operand is read, not written.
bool first_operand_read(const std::string& m) {
  static const std::unordered_set<std::string> s = {
      "sb",   "sh",   "sw",    "swl",  "swr",  "sd",   "sdl",  "sdr",   "sc",    "scd",
      "swc1", "sdc1", "mult",  "multu", "div", "divu", "dmult", "dmultu", "ddiv", "ddivu",
      "mthi", "mtlo", "mtc1",  "dmtc1", "ctc1", "mtc0", "dmtc0", "jr",    "teq",   "tne",
      "mthc1",  // MIPS32r2 (only with --allow-non-vr4300): reads its GPR like mtc1
      "tge",  "tgeu", "tlt",   "tltu", "teqi", "tnei", "tgei", "tgeiu", "tlti",  "tltiu"};
  if (s.count(m)) return true;
  if (starts_with(m, "c.")) return true;  // FPU compare writes the condition bit
  return m[0] == 'b' && m != "break";     // branches read their registers
}

// "16(sp)" -> "sp"; registers inside an operand.
std::vector<std::string> split_operands(const std::string& ops) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : ops) {
    if (ch == ',' || ch == '(' || ch == ')') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (ch != ' ') {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

}  // namespace

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

Insn decode(const std::string& mnemonic, const std::string& operands) {
  Insn in;
  in.mnemonic = mnemonic;
  in.cycles = base_cycles(mnemonic);
  in.vr4300 = vr4300_mnemonics().count(mnemonic) != 0 || is_vr4300_fpu_op(mnemonic);
  in.load = is_load(mnemonic);
  in.call = mnemonic == "jal" || mnemonic == "jalr";
  in.cond_call = starts_with(mnemonic, "bltzal") || starts_with(mnemonic, "bgezal");
  const std::vector<std::string> ops = split_operands(operands);
  in.ret = mnemonic == "jr" && !ops.empty() && ops[0] == "ra";
  const bool writes_first = !first_operand_read(mnemonic) && mnemonic != "j" && mnemonic != "jal";
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const int r = register_index(ops[i]);
    if (r == kNoReg) {
      if (in.cond_call) in.target = static_cast<std::uint32_t>(std::strtoul(ops[i].c_str(), nullptr, 16));
      continue;
    }
    if (i == 0 && writes_first && !(mnemonic == "jalr" && ops.size() == 1)) {
      in.dest = r;
      if (mnemonic == "lwl" || mnemonic == "lwr") in.reads |= std::uint64_t{1} << r;  // merges
    } else {
      in.reads |= std::uint64_t{1} << r;
    }
  }
  return in;
}

bool parse_hex(const std::string& s, std::uint32_t* out) {
  if (s.empty()) return false;
  char* end = nullptr;
  const unsigned long v = std::strtoul(s.c_str(), &end, 16);
  if (*end != '\0') return false;
  *out = static_cast<std::uint32_t>(v);
  return true;
}

bool load_objdump(const std::string& path, Program* prog) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    // "00400730 <turf::sin_q30(turf::Angle)>:"
    if (!line.empty() && line.back() == ':' && line.find(" <") != std::string::npos) {
      std::uint32_t addr = 0;
      if (!parse_hex(line.substr(0, line.find(' ')), &addr)) continue;
      const auto lt = line.find(" <");
      prog->symbols.push_back(Symbol{addr, 0, line.substr(lt + 2, line.size() - lt - 4)});
      continue;
    }
    // "  400730:\tmult\ta0,a1"
    const auto colon = line.find(":\t");
    if (colon == std::string::npos) continue;
    std::string addr_text = line.substr(0, colon);
    addr_text.erase(0, addr_text.find_first_not_of(' '));
    std::uint32_t addr = 0;
    if (!parse_hex(addr_text, &addr)) continue;
    std::string rest = line.substr(colon + 2);
    const auto tab = rest.find('\t');
    std::string mnemonic = rest.substr(0, tab);
    std::string operands = tab == std::string::npos ? "" : rest.substr(tab + 1);
    const auto hash = operands.find(" <");  // "jal 400730 <f>"
    if (hash != std::string::npos) operands.erase(hash);
    while (!mnemonic.empty() && mnemonic.back() == ' ') mnemonic.pop_back();
    prog->insns[addr] = decode(mnemonic, operands);
  }
  std::sort(prog->symbols.begin(), prog->symbols.end(),
            [](const Symbol& a, const Symbol& b) { return a.start < b.start; });
  for (std::size_t i = 0; i < prog->symbols.size(); ++i) {
    prog->symbols[i].end =
        i + 1 < prog->symbols.size() ? prog->symbols[i + 1].start : prog->symbols[i].start + 4;
  }
  return true;
}

}  // namespace cyclecount
