// cyclecount: instruction counts and estimated NEC VR4300 cycles for the calls
// of named functions in a static mipsel program, from a qemu-user trace.
//
//   qemu-mipsel -d in_asm,exec,nochain -D LOG PROGRAM      (toolchain/cycles runs it)
//   cyclecount --objdump DUMP [--format text|tsv] [--per-call FILE] [--allow-non-vr4300 CYCLES]
//              --function NAME... < LOG
//
// DUMP is `objdump -d -z -M no-aliases -C --no-show-raw-insn PROGRAM` (-z:
// runs of zero words, i.e. NOPs, are listed rather than elided as "..."). The trace
// gives, for every executed translation block (TB), its start address; the
// in_asm part gives each TB's length. Each instruction is looked up in DUMP.
//
// What is measured: every call of a named function, from its entry to its
// return, *including everything it calls*. Calls are followed by a shadow
// call depth: jal/jalr (and a taken bgezal/bltzal) enter, `jr ra` returns; a
// tail call (`j`) stays at the same depth, so it is counted as part of the
// caller, as it should be. A call that recurses into the same function is one
// measurement.
//
// Cycle model (docs/performance.md; NEC VR4300 User's Manual, tables 3-12,
// 7-14, 11-1): one cycle per instruction (delay slots included), plus the
// latency table below charged on the instruction itself (as if its result were
// needed at once: an upper bound for code that reads HI/LO immediately, which
// is what GCC emits), plus one cycle when an instruction reads the register
// loaded by the instruction executed just before it (load interlock). Cache
// misses, TLB misses and the FPU's own interlocks are not modelled.
//
// Any executed instruction the VR4300 lacks (MIPS32/64 additions such as mul,
// clz, movn, movz, madd, seb, ext, ins, rdhwr, pref) inside a measured call is
// an error: exit status 3 with the addresses.
//
// Options:
//   --per-call FILE          also writes every measured call, in order, to FILE:
//                            "function call insns cycles non_vr4300" (TSV).
//   --allow-non-vr4300 C     for code that is not the target's (Debian's MIPS32r2
//                            libc and libm under the double reference): such
//                            instructions are counted at C cycles each instead of
//                            rejected, and the report says how many there were,
//                            by mnemonic (text) or in an extra last column
//                            "non_vr4300" (tsv: the median per call). Without it
//                            they stay an error.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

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

constexpr int kNoReg = -1;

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

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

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

// ---------------------------------------------------------------- program

struct Symbol {
  std::uint32_t start = 0;
  std::uint32_t end = 0;
  std::string name;
};

struct Program {
  std::unordered_map<std::uint32_t, Insn> insns;
  std::vector<Symbol> symbols;  // sorted by start
};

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

// ---------------------------------------------------------------- measuring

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

std::uint64_t median(std::vector<std::uint64_t> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];  // lower median: an observed value
}

int usage() {
  std::fprintf(stderr,
               "usage: cyclecount --objdump DUMP [--format text|tsv] [--per-call FILE] [--allow-non-vr4300 CYCLES]\n"
               "                  --function NAME... < QEMU_LOG\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string dump_path, format = "text", per_call_path;
  std::vector<std::string> queries;
  int foreign_cost = 0;  // 0: non-VR4300 instructions are errors
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--objdump" && i + 1 < argc) {
      dump_path = argv[++i];
    } else if (a == "--function" && i + 1 < argc) {
      queries.push_back(argv[++i]);
    } else if (a == "--format" && i + 1 < argc) {
      format = argv[++i];
    } else if (a == "--per-call" && i + 1 < argc) {
      per_call_path = argv[++i];
    } else if (a == "--allow-non-vr4300" && i + 1 < argc) {
      char* end = nullptr;
      const long c = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || c < 1 || c > 1000) return usage();
      foreign_cost = static_cast<int>(c);
    } else {
      return usage();
    }
  }
  if (dump_path.empty() || queries.empty() || (format != "text" && format != "tsv")) return usage();

  Program prog;
  if (!load_objdump(dump_path, &prog)) {
    std::fprintf(stderr, "cyclecount: cannot read %s\n", dump_path.c_str());
    return 2;
  }
  std::vector<Measure> measures;
  std::unordered_map<std::uint32_t, std::size_t> entry_of;
  for (const std::string& q : queries) {
    std::vector<const Symbol*> hits;
    for (const Symbol& s : prog.symbols) {
      if (s.name == q || (s.name.size() > q.size() && s.name.compare(0, q.size(), q) == 0 &&
                          s.name[q.size()] == '(')) {
        hits.push_back(&s);
      }
    }
    if (hits.size() != 1) {
      std::fprintf(stderr, "cyclecount: function '%s' %s\n", q.c_str(),
                   hits.empty() ? "not found in the program" : "is ambiguous:");
      for (const Symbol* s : hits) std::fprintf(stderr, "  %s\n", s->name.c_str());
      return 2;
    }
    Measure m;
    m.query = q;
    m.symbol = *hits[0];
    entry_of[m.symbol.start] = measures.size();
    measures.push_back(m);
  }

  // TB lengths: by host code pointer (exact), else by guest pc (latest).
  std::unordered_map<std::uint64_t, std::uint32_t> len_by_host;
  std::unordered_map<std::uint32_t, std::uint32_t> len_by_pc;
  std::uint32_t pending_pc = 0, pending_len = 0;
  bool in_block = false, pending = false;

  int depth = 0;
  const Insn unknown = decode("?", "");
  const Insn* prev = nullptr;
  bool cond_call_pending = false;
  std::uint32_t cond_call_target = 0;
  std::uint64_t trace_lines = 0;

  std::string line;
  while (std::getline(std::cin, line)) {
    if (starts_with(line, "IN:")) {
      in_block = true;
      pending = false;
      pending_len = 0;
      continue;
    }
    if (in_block) {
      std::uint32_t addr = 0;
      if (starts_with(line, "0x") && parse_hex(line.substr(2, line.find(':') - 2), &addr)) {
        if (pending_len == 0) pending_pc = addr;
        ++pending_len;
        continue;
      }
      if (pending_len > 0) {
        pending = true;
        len_by_pc[pending_pc] = pending_len;
      }
      in_block = false;
    }
    if (!starts_with(line, "Trace ")) continue;
    // "Trace 0: 0x7f09c80000c0 [00000000/004005a0/000000e2/00000200] sym"
    const auto colon = line.find(": 0x");
    const auto lb = line.find('[');
    const auto slash = line.find('/', lb);
    if (colon == std::string::npos || lb == std::string::npos || slash == std::string::npos) continue;
    const std::uint64_t host = std::strtoull(line.c_str() + colon + 4, nullptr, 16);
    std::uint32_t pc = 0;
    if (!parse_hex(line.substr(slash + 1, line.find('/', slash + 1) - slash - 1), &pc)) continue;
    ++trace_lines;
    if (pending && pending_pc == pc) len_by_host[host] = pending_len;
    pending = false;
    std::uint32_t len = 0;
    if (auto it = len_by_host.find(host); it != len_by_host.end()) {
      len = it->second;
    } else if (auto jt = len_by_pc.find(pc); jt != len_by_pc.end()) {
      len = jt->second;
    } else {
      std::fprintf(stderr, "cyclecount: TB at 0x%08x executed but never listed (need -d in_asm)\n", pc);
      return 2;
    }

    if (cond_call_pending && pc == cond_call_target) ++depth;
    cond_call_pending = false;
    if (auto e = entry_of.find(pc); e != entry_of.end() && !measures[e->second].active) {
      Measure& m = measures[e->second];
      m.active = true;
      m.start_depth = depth;
      m.cur_insns = m.cur_cycles = m.cur_foreign = 0;
    }

    bool any_active = false;
    for (const Measure& m : measures) any_active = any_active || m.active;
    int depth_change = 0;
    for (std::uint32_t i = 0; i < len; ++i) {
      const std::uint32_t addr = pc + 4 * i;
      auto it = prog.insns.find(addr);
      const Insn& in = it == prog.insns.end() ? unknown : it->second;
      int stall = 0;
      if (prev != nullptr && prev->load && prev->dest > 0 && ((in.reads >> prev->dest) & 1u) &&
          !((prev->mnemonic == "lwl" || prev->mnemonic == "lwr") &&
            (in.mnemonic == "lwl" || in.mnemonic == "lwr"))) {
        stall = 1;
      }
      if (any_active) {
        // A non-VR4300 instruction costs foreign_cost when allowed (else it is an error).
        const int cycles = in.vr4300 || foreign_cost == 0 ? in.cycles : foreign_cost;
        for (Measure& m : measures) {
          if (!m.active) continue;
          ++m.cur_insns;
          m.cur_cycles += static_cast<std::uint64_t>(cycles + stall);
          m.load_stalls += static_cast<std::uint64_t>(stall);
          m.latency_cycles += static_cast<std::uint64_t>(cycles - 1);
          ++m.histogram[in.mnemonic];
          if (!in.vr4300) {
            ++m.forbidden[addr];
            ++m.foreign[in.mnemonic];
            ++m.cur_foreign;
          }
        }
      }
      if (in.call) ++depth_change;
      if (in.ret) --depth_change;
      if (in.cond_call) {
        cond_call_pending = true;
        cond_call_target = in.target;
      }
      prev = &in;
    }
    depth += depth_change;
    for (Measure& m : measures) {
      if (m.active && depth < m.start_depth) {
        m.active = false;
        m.insns_per_call.push_back(m.cur_insns);
        m.cycles_per_call.push_back(m.cur_cycles);
        m.foreign_per_call.push_back(m.cur_foreign);
      }
    }
  }
  if (trace_lines == 0) {
    std::fprintf(stderr, "cyclecount: no 'Trace' lines in the log (need -d exec,nochain)\n");
    return 2;
  }

  int status = 0;
  if (!per_call_path.empty()) {
    std::FILE* f = std::fopen(per_call_path.c_str(), "w");
    if (f == nullptr) {
      std::fprintf(stderr, "cyclecount: cannot write %s\n", per_call_path.c_str());
      return 2;
    }
    std::fprintf(f, "function\tcall\tinsns\tcycles\tnon_vr4300\n");
    for (const Measure& m : measures) {
      for (std::size_t i = 0; i < m.cycles_per_call.size(); ++i) {
        std::fprintf(f, "%s\t%zu\t%llu\t%llu\t%llu\n", m.query.c_str(), i,
                     static_cast<unsigned long long>(m.insns_per_call[i]),
                     static_cast<unsigned long long>(m.cycles_per_call[i]),
                     static_cast<unsigned long long>(m.foreign_per_call[i]));
      }
    }
    if (std::fclose(f) != 0) {
      std::fprintf(stderr, "cyclecount: cannot write %s\n", per_call_path.c_str());
      return 2;
    }
  }
  if (format == "tsv") {
    std::printf("function\tcalls\tinsns_median\tinsns_min\tinsns_max\tcycles_median\tcycles_min\tcycles_max%s\n",
                foreign_cost != 0 ? "\tnon_vr4300" : "");
  }
  for (Measure& m : measures) {
    const std::size_t calls = m.cycles_per_call.size();
    std::uint64_t total_insns = 0, total_cycles = 0;
    for (std::uint64_t v : m.insns_per_call) total_insns += v;
    for (std::uint64_t v : m.cycles_per_call) total_cycles += v;
    const auto lo_hi = [](const std::vector<std::uint64_t>& v) {
      if (v.empty()) return std::make_pair(std::uint64_t{0}, std::uint64_t{0});
      const auto mm = std::minmax_element(v.begin(), v.end());
      return std::make_pair(*mm.first, *mm.second);
    };
    const auto ins = lo_hi(m.insns_per_call), cyc = lo_hi(m.cycles_per_call);
    if (format == "tsv") {
      std::printf("%s\t%zu\t%llu\t%llu\t%llu\t%llu\t%llu\t%llu", m.query.c_str(), calls,
                  static_cast<unsigned long long>(median(m.insns_per_call)),
                  static_cast<unsigned long long>(ins.first), static_cast<unsigned long long>(ins.second),
                  static_cast<unsigned long long>(median(m.cycles_per_call)),
                  static_cast<unsigned long long>(cyc.first), static_cast<unsigned long long>(cyc.second));
      if (foreign_cost != 0) std::printf("\t%llu", static_cast<unsigned long long>(median(m.foreign_per_call)));
      std::printf("\n");
    } else {
      std::printf("function %s [0x%08x, 0x%08x)\n", m.symbol.name.c_str(), m.symbol.start, m.symbol.end);
      std::printf("  calls                 %zu\n", calls);
      std::printf("  instructions per call median %llu  min %llu  max %llu  (total %llu)\n",
                  static_cast<unsigned long long>(median(m.insns_per_call)),
                  static_cast<unsigned long long>(ins.first), static_cast<unsigned long long>(ins.second),
                  static_cast<unsigned long long>(total_insns));
      const std::uint64_t med = median(m.cycles_per_call);
      std::printf("  VR4300 cycles per call median %llu  min %llu  max %llu  (total %llu; %.2f us/call at 100 MHz)\n",
                  static_cast<unsigned long long>(med), static_cast<unsigned long long>(cyc.first),
                  static_cast<unsigned long long>(cyc.second), static_cast<unsigned long long>(total_cycles),
                  static_cast<double>(med) / 100.0);
      std::printf("  of which load-use stalls %llu, multiply/divide/FPU latency %llu (totals)\n",
                  static_cast<unsigned long long>(m.load_stalls),
                  static_cast<unsigned long long>(m.latency_cycles));
      std::vector<std::pair<std::uint64_t, std::string>> hist;
      for (const auto& kv : m.histogram) hist.emplace_back(kv.second, kv.first);
      std::sort(hist.begin(), hist.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
      });
      std::printf("  opcodes (executed, per call):");
      for (std::size_t i = 0; i < hist.size(); ++i) {
        std::printf("%s %s %.2f", i % 8 == 0 ? "\n   " : "", hist[i].second.c_str(),
                    calls ? static_cast<double>(hist[i].first) / static_cast<double>(calls) : 0.0);
      }
      std::printf("\n");
      if (foreign_cost != 0) {
        std::uint64_t total_foreign = 0;
        for (std::uint64_t v : m.foreign_per_call) total_foreign += v;
        const auto fr = lo_hi(m.foreign_per_call);
        std::printf("  non-VR4300 instructions (--allow-non-vr4300: %d cycles each) per call median %llu  min %llu"
                    "  max %llu  (total %llu)",
                    foreign_cost, static_cast<unsigned long long>(median(m.foreign_per_call)),
                    static_cast<unsigned long long>(fr.first), static_cast<unsigned long long>(fr.second),
                    static_cast<unsigned long long>(total_foreign));
        std::size_t k = 0;
        for (const auto& kv : m.foreign) {
          std::printf("%s %s %.2f", k++ % 8 == 0 ? "\n   " : "", kv.first.c_str(),
                      calls ? static_cast<double>(kv.second) / static_cast<double>(calls) : 0.0);
        }
        std::printf("\n");
      }
    }
    if (m.active) {
      std::fprintf(stderr, "cyclecount: %s: a call did not return before the trace ended\n", m.query.c_str());
    }
    if (calls == 0) {
      std::fprintf(stderr, "cyclecount: %s was never called\n", m.query.c_str());
      status = status ? status : 4;
    }
    for (const auto& kv : m.forbidden) {
      if (foreign_cost != 0) break;  // counted and reported above
      std::fprintf(stderr, "cyclecount: error: %s executes '%s' at 0x%08x (%llu times): not a VR4300 instruction\n",
                   m.query.c_str(), prog.insns[kv.first].mnemonic.c_str(), kv.first,
                   static_cast<unsigned long long>(kv.second));
      status = 3;
    }
  }
  return status;
}
