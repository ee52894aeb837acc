#include "reference/io/daisy.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "reference/io/file_error.hpp"

namespace locoid::io {
namespace {

std::ifstream open(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file, "open", "cannot read the file", "check the path");
  return in;
}

std::string line_at(int number) { return "line " + std::to_string(number); }

// Parses every token of `line` as a finite double; false if the line holds anything else.
bool parse_numbers(const std::string& line, std::vector<double>& out) {
  std::istringstream tokens(line);
  std::string token;
  out.clear();
  while (tokens >> token) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(token, &used);
    } catch (const std::exception&) {
      return false;
    }
    if (used != token.size() || !std::isfinite(value)) return false;
    out.push_back(value);
  }
  return true;
}

Eigen::MatrixXd to_matrix(const std::vector<std::vector<double>>& rows) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()),
                    rows.empty() ? 0 : static_cast<Eigen::Index>(rows.front().size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    for (Eigen::Index j = 0; j < M.cols(); ++j)
      M(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return M;
}

}  // namespace

Eigen::MatrixXd read_numeric_table(const std::filesystem::path& file) {
  std::ifstream in = open(file);
  std::vector<std::vector<double>> rows;
  std::vector<double> values;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!parse_numbers(line, values))
      throw FileError(
          file,
          line_at(number),
          "expected whitespace-separated finite numbers, got '" + line.substr(0, 60) + "'");
    if (values.empty()) continue;
    if (!rows.empty() && values.size() != rows.front().size())
      throw FileError(file,
                      line_at(number),
                      "expected " + std::to_string(rows.front().size()) + " columns, got " +
                          std::to_string(values.size()),
                      "every sample needs the same columns");
    rows.push_back(values);
  }
  if (rows.empty()) throw FileError(file, "contents", "expected a numeric table, found none");
  return to_matrix(rows);
}

Eigen::MatrixXd read_diary_matrix(const std::filesystem::path& file, const std::string& name) {
  std::ifstream in = open(file);
  std::string line;
  int number = 0;
  bool found = false;
  while (!found && std::getline(in, line)) {
    ++number;
    std::istringstream tokens(line);
    std::string first, second;
    found = (tokens >> first >> second) && first == name && second == "=";
  }
  if (!found) throw FileError(file, name, "no '" + name + " =' block found");
  // Blocks of rows, optionally preceded by "Columns i through j" / "Columns i and j" / "Column i"
  // headers (Octave names a last block of one column in the singular); the matrix ends at the
  // first line that is neither numbers nor a header.
  std::vector<std::vector<std::vector<double>>> blocks(1);
  std::vector<double> values;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    if ((words >> word) && (word == "Column" || word == "Columns")) {
      if (!blocks.back().empty()) blocks.emplace_back();
      continue;
    }
    if (!parse_numbers(line, values)) break;
    if (values.empty()) continue;
    blocks.back().push_back(values);
  }
  std::vector<std::vector<double>> rows = blocks.front();
  for (std::size_t b = 1; b < blocks.size(); ++b) {
    if (blocks[b].size() != rows.size())
      throw FileError(file,
                      line_at(number),
                      "column block of " + name + " has " + std::to_string(blocks[b].size()) +
                          " rows, expected " + std::to_string(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i)
      rows[i].insert(rows[i].end(), blocks[b][i].begin(), blocks[b][i].end());
  }
  for (const auto& row : rows)
    if (row.size() != rows.front().size()) throw FileError(file, name, "rows of different widths");
  if (rows.empty()) throw FileError(file, name, "the block holds no numbers");
  return to_matrix(rows);
}

}  // namespace locoid::io
