// A table of text cells, written as markdown or as CSV (host only): the
// experiments' summaries are built once, as rows, and printed either way.
#ifndef TURF_EVAL_TABLE_HPP
#define TURF_EVAL_TABLE_HPP

#include <string>
#include <vector>

namespace turf {
namespace eval {

class Table {
 public:
  explicit Table(std::vector<std::string> header) : header_(std::move(header)) {}
  Table& row(std::vector<std::string> cells);
  std::size_t rows() const { return rows_.size(); }
  // "| a | b |\n|---|---|\n| 1 | 2 |\n"
  std::string markdown() const;
  // "a,b\n1,2\n" (cells are written as they are: the experiments' cells hold no commas)
  std::string csv() const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// Whole numbers as cells.
inline std::string cell(int n) { return std::to_string(n); }
// A flag as a CSV cell: "1" or "0".
inline std::string flag(bool b) { return b ? "1" : "0"; }

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_TABLE_HPP
