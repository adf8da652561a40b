// The cycle counter's replay of a qemu-user trace (toolchain/cyclecount.cpp:
// what is measured and the cycle model): each executed translation block's
// instructions, charged to every measured call in progress, with the shadow
// call depth that tells where a call ends.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <string>
#include <unordered_map>
#include <vector>

#include "cyclecount.hpp"

namespace cyclecount {

namespace {

// The TB listings (-d in_asm): each TB's length, by host code pointer
// (exact), else by guest pc (latest).
class TbLengths {
 public:
  // Takes a line of the log; true when it was part of a TB's listing (and
  // so nothing else).
  bool listing_line(const std::string& line) {
    if (starts_with(line, "IN:")) {
      in_block_ = true;
      pending_ = false;
      pending_len_ = 0;
      return true;
    }
    if (in_block_) {
      std::uint32_t addr = 0;
      if (starts_with(line, "0x") && parse_hex(line.substr(2, line.find(':') - 2), &addr)) {
        if (pending_len_ == 0) pending_pc_ = addr;
        ++pending_len_;
        return true;
      }
      if (pending_len_ > 0) {
        pending_ = true;
        len_by_pc_[pending_pc_] = pending_len_;
      }
      in_block_ = false;
    }
    return false;
  }

  // The length of the TB executed at host code `host`, guest `pc` (the TB
  // listed last, when it is the first to run there). False when the TB was
  // never listed.
  bool executed(std::uint64_t host, std::uint32_t pc, std::uint32_t* len) {
    if (pending_ && pending_pc_ == pc) len_by_host_[host] = pending_len_;
    pending_ = false;
    if (auto it = len_by_host_.find(host); it != len_by_host_.end()) {
      *len = it->second;
    } else if (auto jt = len_by_pc_.find(pc); jt != len_by_pc_.end()) {
      *len = jt->second;
    } else {
      return false;
    }
    return true;
  }

 private:
  std::unordered_map<std::uint64_t, std::uint32_t> len_by_host_;
  std::unordered_map<std::uint32_t, std::uint32_t> len_by_pc_;
  std::uint32_t pending_pc_ = 0, pending_len_ = 0;
  bool in_block_ = false, pending_ = false;
};

// "Trace 0: 0x7f09c80000c0 [00000000/004005a0/000000e2/00000200] sym": the
// host code pointer and the guest pc. False when the line is not one.
bool parse_trace_line(const std::string& line, std::uint64_t* host, std::uint32_t* pc) {
  const auto colon = line.find(": 0x");
  const auto lb = line.find('[');
  const auto slash = line.find('/', lb);
  if (colon == std::string::npos || lb == std::string::npos || slash == std::string::npos) return false;
  *host = std::strtoull(line.c_str() + colon + 4, nullptr, 16);
  return parse_hex(line.substr(slash + 1, line.find('/', slash + 1) - slash - 1), pc);
}

// What the replay carries from one TB to the next.
struct Cpu {
  int depth = 0;                 // the shadow call depth
  const Insn* prev = nullptr;    // the instruction executed last (load interlock)
  bool cond_call_pending = false;  // a bltzal/bgezal executed: a call if the next TB is its target
  std::uint32_t cond_call_target = 0;
};

// One cycle when `in` reads the register that `prev`, a load, wrote (an
// lwl/lwr pair merges without one).
int load_stall(const Insn* prev, const Insn& in) {
  if (prev != nullptr && prev->load && prev->dest > 0 && ((in.reads >> prev->dest) & 1u) &&
      !((prev->mnemonic == "lwl" || prev->mnemonic == "lwr") && (in.mnemonic == "lwl" || in.mnemonic == "lwr"))) {
    return 1;
  }
  return 0;
}

// Instruction `in` at `addr`, charged to every measured call in progress.
void charge(const Insn& in, std::uint32_t addr, int stall, int foreign_cost, std::vector<Measure>* measures) {
  // A non-VR4300 instruction costs foreign_cost when allowed (else it is an error).
  const int cycles = in.vr4300 || foreign_cost == 0 ? in.cycles : foreign_cost;
  for (Measure& m : *measures) {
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

// The TB of `len` instructions at `pc`, executed: a measured function's call
// begins at its entry and ends when the depth falls below where it began.
void execute_tb(const Program& prog, const std::unordered_map<std::uint32_t, std::size_t>& entry_of, std::uint32_t pc,
                std::uint32_t len, int foreign_cost, Cpu* cpu, std::vector<Measure>* measures) {
  static const Insn unknown = decode("?", "");
  if (cpu->cond_call_pending && pc == cpu->cond_call_target) ++cpu->depth;
  cpu->cond_call_pending = false;
  if (auto e = entry_of.find(pc); e != entry_of.end() && !(*measures)[e->second].active) {
    Measure& m = (*measures)[e->second];
    m.active = true;
    m.start_depth = cpu->depth;
    m.cur_insns = m.cur_cycles = m.cur_foreign = 0;
  }
  bool any_active = false;
  for (const Measure& m : *measures) any_active = any_active || m.active;
  int depth_change = 0;
  for (std::uint32_t i = 0; i < len; ++i) {
    const std::uint32_t addr = pc + 4 * i;
    auto it = prog.insns.find(addr);
    const Insn& in = it == prog.insns.end() ? unknown : it->second;
    const int stall = load_stall(cpu->prev, in);
    if (any_active) charge(in, addr, stall, foreign_cost, measures);
    if (in.call) ++depth_change;
    if (in.ret) --depth_change;
    if (in.cond_call) {
      cpu->cond_call_pending = true;
      cpu->cond_call_target = in.target;
    }
    cpu->prev = &in;
  }
  cpu->depth += depth_change;
  for (Measure& m : *measures) {
    if (m.active && cpu->depth < m.start_depth) {
      m.active = false;
      m.insns_per_call.push_back(m.cur_insns);
      m.cycles_per_call.push_back(m.cur_cycles);
      m.foreign_per_call.push_back(m.cur_foreign);
    }
  }
}

}  // namespace

int replay_trace(std::istream& in, const Program& prog, int foreign_cost, std::vector<Measure>* measures) {
  std::unordered_map<std::uint32_t, std::size_t> entry_of;
  for (std::size_t i = 0; i < measures->size(); ++i) entry_of[(*measures)[i].symbol.start] = i;
  TbLengths lengths;
  Cpu cpu;
  std::uint64_t trace_lines = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (lengths.listing_line(line)) continue;
    if (!starts_with(line, "Trace ")) continue;
    std::uint64_t host = 0;
    std::uint32_t pc = 0;
    if (!parse_trace_line(line, &host, &pc)) continue;
    ++trace_lines;
    std::uint32_t len = 0;
    if (!lengths.executed(host, pc, &len)) {
      std::fprintf(stderr, "cyclecount: TB at 0x%08x executed but never listed (need -d in_asm)\n", pc);
      return 2;
    }
    execute_tb(prog, entry_of, pc, len, foreign_cost, &cpu, measures);
  }
  if (trace_lines == 0) {
    std::fprintf(stderr, "cyclecount: no 'Trace' lines in the log (need -d exec,nochain)\n");
    return 2;
  }
  return 0;
}

}  // namespace cyclecount
