// The Octave diary reader of the DaISy reference results.
#include "reference/io/daisy.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "reference/io/file_error.hpp"

namespace locoid::io {
namespace {

std::filesystem::path write_diary(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  return file;
}

TEST(DiaryMatrix, JoinsColumnBlocksIncludingASingularColumnHeader) {
  // Octave prints a last block of one column as "Column 3", not "Columns 3 through 3".
  const auto file = write_diary("locoid_diary_blocks.dia",
                                "A =\n\n Columns 1 and 2:\n\n  1  2\n  4  5\n\n Column 3:\n\n  3\n"
                                "  6\n\nB =\n  7\n");
  const Eigen::MatrixXd A = read_diary_matrix(file, "A");
  ASSERT_EQ(A.rows(), 2);
  ASSERT_EQ(A.cols(), 3);
  EXPECT_EQ(A, (Eigen::MatrixXd(2, 3) << 1, 2, 3, 4, 5, 6).finished());
  std::filesystem::remove(file);
}

TEST(DiaryMatrix, RejectsBlocksOfDifferentHeights) {
  const auto file = write_diary("locoid_diary_ragged.dia",
                                "A =\n Columns 1 and 2:\n  1  2\n  4  5\n Column 3:\n  3\n");
  EXPECT_THROW(read_diary_matrix(file, "A"), FileError);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace locoid::io
