// The chunked reader: hyperslabs of contiguous and chunked files give the whole-file reader's
// values bit for bit, the streamed writer gives read_dataset's file, and bad files fail clearly.
#include "reference/io/dataset_reader.hpp"

#include <limits>

#include "tests/reference/io/hdf5_test_support.hpp"

namespace locoid::io::testing {
namespace {

class DatasetReaderTest : public Hdf5FileTest {};

// Every range [first, first + count) of every experiment, read by hyperslab, equals the columns
// of the whole-file read.
void expect_ranges_match(const DatasetReader& reader, const DatasetFile& whole) {
  ASSERT_EQ(reader.experiments(), whole.experiments.size());
  EXPECT_EQ(reader.inputs(), whole.experiments[0].u.rows());
  EXPECT_EQ(reader.outputs(), whole.experiments[0].y.rows());
  Experiment piece;
  for (std::size_t j = 0; j < whole.experiments.size(); ++j) {
    const Experiment& e = whole.experiments[j];
    ASSERT_EQ(reader.samples(j), e.samples());
    for (const Eigen::Index count : {1, 3, 7})
      for (Eigen::Index first = 0; first + count <= e.samples(); first += 5) {
        reader.read(j, first, count, piece);
        EXPECT_TRUE(piece.u == e.u.middleCols(first, count)) << "u " << j << " at " << first;
        EXPECT_TRUE(piece.y == e.y.middleCols(first, count)) << "y " << j << " at " << first;
      }
  }
}

TEST_F(DatasetReaderTest, HyperslabsOfAContiguousFileMatchTheWholeRead) {
  std::mt19937_64 rng(7);
  const DatasetFile d = full_dataset(rng, 2, 3, 4, 3);
  write_dataset(path("contiguous.h5"), d);  // write_dataset's layout is contiguous
  const DatasetReader reader(path("contiguous.h5"));
  expect_ranges_match(reader, read_dataset(path("contiguous.h5")));
  EXPECT_GT(reader.bytes_read(), 0u);
}

TEST_F(DatasetReaderTest, TheStreamedWriterGivesTheSameFileChunked) {
  std::mt19937_64 rng(8);
  const DatasetFile d = full_dataset(rng, 2, 3, 4, 3);
  // Chunks of 4 rows: every range read above straddles chunk boundaries.
  write_dataset_by_experiment(
      path("chunked.h5"),
      d,
      d.experiments.size(),
      [&](std::size_t j) {
        return ExperimentRecord{d.experiments[j], d.x0[j]};
      },
      4);
  const DatasetFile back = read_dataset(path("chunked.h5"));
  for (std::size_t j = 0; j < d.experiments.size(); ++j) {
    EXPECT_TRUE(back.experiments[j].u == d.experiments[j].u);
    EXPECT_TRUE(back.experiments[j].y == d.experiments[j].y);
    EXPECT_EQ(back.x0[j].has_value(), d.x0[j].has_value());
  }
  EXPECT_TRUE(back.truth->A == d.truth->A);
  EXPECT_EQ(back.truth_attributes, d.truth_attributes);
  expect_ranges_match(DatasetReader(path("chunked.h5")), back);
}

TEST_F(DatasetReaderTest, OutputOnlyDataReadsWithNoInputColumns) {
  std::mt19937_64 rng(9);
  DatasetFile d = full_dataset(rng, 0, 2, 4, 2);
  d.truth.reset();
  write_dataset_by_experiment(
      path("m0.h5"),
      d,
      2,
      [&](std::size_t j) {
        return ExperimentRecord{d.experiments[j], std::nullopt};
      },
      8);
  expect_ranges_match(DatasetReader(path("m0.h5")), read_dataset(path("m0.h5")));
}

TEST_F(DatasetReaderTest, ANonFiniteSampleIsNamedWhenItsChunkIsRead) {
  std::mt19937_64 rng(10);
  DatasetFile d = full_dataset(rng, 1, 2, 4, 2);
  write_dataset(path("nan.h5"), d);
  d.experiments[1].y(1, 9) = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values(static_cast<std::size_t>(d.experiments[1].y.size()));
  Eigen::Map<Eigen::MatrixXd>(values.data(), 2, d.experiments[1].samples()) = d.experiments[1].y;
  put_dataset(path("nan.h5"),
              "/experiments/001/y",
              {static_cast<hsize_t>(d.experiments[1].samples()), 2},
              values);
  Experiment piece;
  {
    const DatasetReader reader(path("nan.h5"));  // opening reads no samples
    reader.read(1, 0, 9, piece);                 // the NaN is not in this range
  }
  expect_file_error(
      [&] {
        const DatasetReader reader(path("nan.h5"));
        reader.read(1, 5, 10, piece);
      },
      {"nan.h5", "/experiments/001/y", "NaN", "sample 9, channel 1"});
}

TEST_F(DatasetReaderTest, MismatchedShapesFailAtOpening) {
  std::mt19937_64 rng(11);
  const DatasetFile d = full_dataset(rng, 2, 3, 4, 2);
  write_dataset(path("bad.h5"), d);
  put_dataset(path("bad.h5"), "/experiments/001/u", {27, 1}, std::vector<double>(27, 0.0));
  expect_file_error([&] { DatasetReader reader(path("bad.h5")); },
                    {"bad.h5", "/experiments/001/u", "expected 2 columns", "found shape (27, 1)"});
}

}  // namespace
}  // namespace locoid::io::testing
