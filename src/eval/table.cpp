#include "eval/table.hpp"

namespace turf {
namespace eval {

namespace {

std::string joined(const std::vector<std::string>& cells, const char* before, const char* between,
                   const char* after) {
  std::string out = before;
  for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? between : "") + cells[i];
  return out + after;
}

// "| a | b |", an empty cell as "| |".
std::string markdown_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += c.empty() ? " |" : " " + c + " |";
  return out + "\n";
}

}  // namespace

Table& Table::row(std::vector<std::string> cells) {
  rows_.push_back(std::move(cells));
  return *this;
}

std::string Table::markdown() const {
  std::string out = markdown_row(header_);
  out += joined(std::vector<std::string>(header_.size(), "---"), "|", "|", "|\n");
  for (const auto& r : rows_) out += markdown_row(r);
  return out;
}

std::string Table::csv() const {
  std::string out = joined(header_, "", ",", "\n");
  for (const auto& r : rows_) out += joined(r, "", ",", "\n");
  return out;
}

}  // namespace eval
}  // namespace turf
