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
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "cyclecount.hpp"

namespace {

using namespace cyclecount;

struct Options {
  std::string dump_path, format = "text", per_call_path;
  std::vector<std::string> queries;
  int foreign_cost = 0;  // 0: non-VR4300 instructions are errors
};

int usage() {
  std::fprintf(stderr,
               "usage: cyclecount --objdump DUMP [--format text|tsv] [--per-call FILE] [--allow-non-vr4300 CYCLES]\n"
               "                  --function NAME... < QEMU_LOG\n");
  return 2;
}

// False on arguments that are not the usage.
bool parse_options(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--objdump" && i + 1 < argc) {
      o->dump_path = argv[++i];
    } else if (a == "--function" && i + 1 < argc) {
      o->queries.push_back(argv[++i]);
    } else if (a == "--format" && i + 1 < argc) {
      o->format = argv[++i];
    } else if (a == "--per-call" && i + 1 < argc) {
      o->per_call_path = argv[++i];
    } else if (a == "--allow-non-vr4300" && i + 1 < argc) {
      char* end = nullptr;
      const long c = std::strtol(argv[++i], &end, 10);
      if (*end != '\0' || c < 1 || c > 1000) return false;
      o->foreign_cost = static_cast<int>(c);
    } else {
      return false;
    }
  }
  return !o->dump_path.empty() && !o->queries.empty() && (o->format == "text" || o->format == "tsv");
}

// Each query's function: the symbol of that name, or whose name is it and
// its parameter list. False (with a message) when one is missing or ambiguous.
bool find_functions(const Program& prog, const std::vector<std::string>& queries, std::vector<Measure>* measures) {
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
      return false;
    }
    Measure m;
    m.query = q;
    m.symbol = *hits[0];
    measures->push_back(m);
  }
  return true;
}

std::uint64_t median(std::vector<std::uint64_t> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[(v.size() - 1) / 2];  // lower median: an observed value
}

std::pair<std::uint64_t, std::uint64_t> lo_hi(const std::vector<std::uint64_t>& v) {
  if (v.empty()) return std::make_pair(std::uint64_t{0}, std::uint64_t{0});
  const auto mm = std::minmax_element(v.begin(), v.end());
  return std::make_pair(*mm.first, *mm.second);
}

std::uint64_t total(const std::vector<std::uint64_t>& v) {
  std::uint64_t t = 0;
  for (std::uint64_t x : v) t += x;
  return t;
}

// --per-call FILE: every measured call, in order. False (with a message)
// when it cannot be written.
bool write_per_call(const std::string& path, const std::vector<Measure>& measures) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "cyclecount: cannot write %s\n", path.c_str());
    return false;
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
    std::fprintf(stderr, "cyclecount: cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}

// One function's line of the TSV report.
void print_tsv(const Measure& m, int foreign_cost) {
  const auto ins = lo_hi(m.insns_per_call), cyc = lo_hi(m.cycles_per_call);
  std::printf("%s\t%zu\t%llu\t%llu\t%llu\t%llu\t%llu\t%llu", m.query.c_str(), m.cycles_per_call.size(),
              static_cast<unsigned long long>(median(m.insns_per_call)),
              static_cast<unsigned long long>(ins.first), static_cast<unsigned long long>(ins.second),
              static_cast<unsigned long long>(median(m.cycles_per_call)),
              static_cast<unsigned long long>(cyc.first), static_cast<unsigned long long>(cyc.second));
  if (foreign_cost != 0) std::printf("\t%llu", static_cast<unsigned long long>(median(m.foreign_per_call)));
  std::printf("\n");
}

// The text report's opcode histogram: most executed first, per call.
void print_histogram(const Measure& m, std::size_t calls) {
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
}

// --allow-non-vr4300: how many such instructions a call ran, and which.
void print_foreign(const Measure& m, std::size_t calls, int foreign_cost) {
  const auto fr = lo_hi(m.foreign_per_call);
  std::printf("  non-VR4300 instructions (--allow-non-vr4300: %d cycles each) per call median %llu  min %llu"
              "  max %llu  (total %llu)",
              foreign_cost, static_cast<unsigned long long>(median(m.foreign_per_call)),
              static_cast<unsigned long long>(fr.first), static_cast<unsigned long long>(fr.second),
              static_cast<unsigned long long>(total(m.foreign_per_call)));
  std::size_t k = 0;
  for (const auto& kv : m.foreign) {
    std::printf("%s %s %.2f", k++ % 8 == 0 ? "\n   " : "", kv.first.c_str(),
                calls ? static_cast<double>(kv.second) / static_cast<double>(calls) : 0.0);
  }
  std::printf("\n");
}

// One function's part of the text report.
void print_text(const Measure& m, int foreign_cost) {
  const std::size_t calls = m.cycles_per_call.size();
  const auto ins = lo_hi(m.insns_per_call), cyc = lo_hi(m.cycles_per_call);
  std::printf("function %s [0x%08x, 0x%08x)\n", m.symbol.name.c_str(), m.symbol.start, m.symbol.end);
  std::printf("  calls                 %zu\n", calls);
  std::printf("  instructions per call median %llu  min %llu  max %llu  (total %llu)\n",
              static_cast<unsigned long long>(median(m.insns_per_call)),
              static_cast<unsigned long long>(ins.first), static_cast<unsigned long long>(ins.second),
              static_cast<unsigned long long>(total(m.insns_per_call)));
  const std::uint64_t med = median(m.cycles_per_call);
  std::printf("  VR4300 cycles per call median %llu  min %llu  max %llu  (total %llu; %.2f us/call at 100 MHz)\n",
              static_cast<unsigned long long>(med), static_cast<unsigned long long>(cyc.first),
              static_cast<unsigned long long>(cyc.second), static_cast<unsigned long long>(total(m.cycles_per_call)),
              static_cast<double>(med) / 100.0);
  std::printf("  of which load-use stalls %llu, multiply/divide/FPU latency %llu (totals)\n",
              static_cast<unsigned long long>(m.load_stalls),
              static_cast<unsigned long long>(m.latency_cycles));
  print_histogram(m, calls);
  if (foreign_cost != 0) print_foreign(m, calls, foreign_cost);
}

// On stderr, what is wrong with one function's measurement; the exit status
// so far, updated (4: never called, 3: non-VR4300 instructions).
int check_measure(const Measure& m, Program* prog, int foreign_cost, int status) {
  if (m.active) {
    std::fprintf(stderr, "cyclecount: %s: a call did not return before the trace ended\n", m.query.c_str());
  }
  if (m.cycles_per_call.empty()) {
    std::fprintf(stderr, "cyclecount: %s was never called\n", m.query.c_str());
    status = status ? status : 4;
  }
  for (const auto& kv : m.forbidden) {
    if (foreign_cost != 0) break;  // counted and reported above
    std::fprintf(stderr, "cyclecount: error: %s executes '%s' at 0x%08x (%llu times): not a VR4300 instruction\n",
                 m.query.c_str(), prog->insns[kv.first].mnemonic.c_str(), kv.first,
                 static_cast<unsigned long long>(kv.second));
    status = 3;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse_options(argc, argv, &o)) return usage();
  Program prog;
  if (!load_objdump(o.dump_path, &prog)) {
    std::fprintf(stderr, "cyclecount: cannot read %s\n", o.dump_path.c_str());
    return 2;
  }
  std::vector<Measure> measures;
  if (!find_functions(prog, o.queries, &measures)) return 2;
  if (const int status = replay_trace(std::cin, prog, o.foreign_cost, &measures); status != 0) return status;
  if (!o.per_call_path.empty() && !write_per_call(o.per_call_path, measures)) return 2;
  if (o.format == "tsv") {
    std::printf("function\tcalls\tinsns_median\tinsns_min\tinsns_max\tcycles_median\tcycles_min\tcycles_max%s\n",
                o.foreign_cost != 0 ? "\tnon_vr4300" : "");
  }
  int status = 0;
  for (const Measure& m : measures) {
    if (o.format == "tsv") {
      print_tsv(m, o.foreign_cost);
    } else {
      print_text(m, o.foreign_cost);
    }
    status = check_measure(m, &prog, o.foreign_cost, status);
  }
  return status;
}
