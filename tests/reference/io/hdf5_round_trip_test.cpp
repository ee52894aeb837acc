// Round trips of dataset and model files, the on-disk layout (C order, shapes) and atomic writes.
#include <fstream>
#include <limits>
#include <sstream>

#include "tests/reference/io/hdf5_test_support.hpp"

namespace locoid::io::testing {
namespace {

// Matrices must come back bit for bit (float64 in, float64 out), including their shape.
void expect_same(const Eigen::MatrixXd& expected, const Eigen::MatrixXd& actual, const char* what) {
  ASSERT_EQ(expected.rows(), actual.rows()) << what;
  ASSERT_EQ(expected.cols(), actual.cols()) << what;
  EXPECT_TRUE(expected == actual) << what << "\nexpected\n" << expected << "\nactual\n" << actual;
}

void expect_same(const StateSpaceModel& expected, const StateSpaceModel& actual) {
  expect_same(expected.A, actual.A, "A");
  expect_same(expected.B, actual.B, "B");
  expect_same(expected.C, actual.C, "C");
  expect_same(expected.D, actual.D, "D");
}

void expect_same(const DatasetFile& expected, const DatasetFile& actual) {
  ASSERT_EQ(expected.experiments.size(), actual.experiments.size());
  for (std::size_t j = 0; j < expected.experiments.size(); ++j) {
    expect_same(expected.experiments[j].u, actual.experiments[j].u, "u");
    expect_same(expected.experiments[j].y, actual.experiments[j].y, "y");
  }
  // The reader gives one x0 entry per experiment; a DatasetFile written without x0 reads back
  // with all of them std::nullopt.
  ASSERT_EQ(actual.x0.size(), expected.experiments.size());
  for (std::size_t j = 0; j < actual.x0.size(); ++j) {
    const bool stored = j < expected.x0.size() && expected.x0[j].has_value();
    ASSERT_EQ(stored, actual.x0[j].has_value()) << "x0 of experiment " << j;
    if (stored) expect_same(*expected.x0[j], *actual.x0[j], "x0");
  }
  EXPECT_EQ(expected.dt, actual.dt);
  ASSERT_EQ(expected.truth.has_value(), actual.truth.has_value());
  if (expected.truth) expect_same(*expected.truth, *actual.truth);
  EXPECT_EQ(expected.truth_attributes, actual.truth_attributes);
}

void expect_same(const ModelFile& expected, const ModelFile& actual) {
  expect_same(expected.model, actual.model);
  ASSERT_EQ(expected.x0.size(), actual.x0.size());
  for (std::size_t j = 0; j < expected.x0.size(); ++j)
    expect_same(expected.x0[j], actual.x0[j], "x0");
  expect_same(expected.singular_values, actual.singular_values, "singular_values");
  EXPECT_EQ(expected.implementation, actual.implementation);
  EXPECT_EQ(expected.seconds, actual.seconds);
  expect_same(expected.operating_point.u_mean, actual.operating_point.u_mean, "u_mean");
  expect_same(expected.operating_point.y_mean, actual.operating_point.y_mean, "y_mean");
  EXPECT_EQ(expected.attributes, actual.attributes);
}

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

using Hdf5RoundTrip = Hdf5FileTest;

TEST_F(Hdf5RoundTrip, DatasetWithTruthX0DtAndAttributes) {
  std::mt19937_64 rng(1);
  const DatasetFile d = full_dataset(rng);
  write_dataset(path("d.h5"), d);
  expect_same(d, read_dataset(path("d.h5")));
}

TEST_F(Hdf5RoundTrip, MinimalDataset) {
  std::mt19937_64 rng(2);
  DatasetFile d;
  d.experiments.push_back({random_matrix(rng, 1, 30), random_matrix(rng, 2, 30)});
  write_dataset(path("d.h5"), d);
  const DatasetFile back = read_dataset(path("d.h5"));
  expect_same(d, back);
  EXPECT_FALSE(back.dt.has_value());
  EXPECT_FALSE(back.truth.has_value());
  EXPECT_TRUE(back.truth_attributes.empty());
}

TEST_F(Hdf5RoundTrip, OutputOnlyDatasetHasZeroInputColumns) {
  std::mt19937_64 rng(3);
  DatasetFile d = full_dataset(rng, /*m=*/0, /*p=*/2, /*n=*/3, /*experiments=*/3);
  write_dataset(path("d.h5"), d);
  EXPECT_EQ(raw_dims(path("d.h5"), "/experiments/001/u"), (std::vector<hsize_t>{27, 0}));
  EXPECT_EQ(raw_dims(path("d.h5"), "/truth/B"), (std::vector<hsize_t>{3, 0}));
  EXPECT_EQ(raw_dims(path("d.h5"), "/truth/D"), (std::vector<hsize_t>{2, 0}));
  const DatasetFile back = read_dataset(path("d.h5"));
  expect_same(d, back);
  EXPECT_EQ(back.experiments[1].u.rows(), 0);
  EXPECT_EQ(back.experiments[1].u.cols(), 27);
  EXPECT_EQ(back.truth->B.rows(), 3);
}

TEST_F(Hdf5RoundTrip, ModelWithEverything) {
  std::mt19937_64 rng(4);
  const ModelFile f = full_model(rng);
  write_model(path("m.h5"), f);
  expect_same(f, read_model(path("m.h5")));
}

TEST_F(Hdf5RoundTrip, ModelWithoutOptionalParts) {
  std::mt19937_64 rng(5);
  ModelFile f;
  f.model = random_model(rng, 2, 1, 1);
  f.implementation = "n4sid-py";
  write_model(path("m.h5"), f);
  const ModelFile back = read_model(path("m.h5"));
  expect_same(f, back);
  EXPECT_TRUE(back.x0.empty());
  EXPECT_EQ(back.singular_values.size(), 0);
  EXPECT_EQ(back.operating_point.u_mean.size(), 0);
  EXPECT_EQ(back.operating_point.y_mean.size(), 0);
}

TEST_F(Hdf5RoundTrip, OutputOnlyModelWithOnlyOutputMeans) {
  std::mt19937_64 rng(6);
  ModelFile f = full_model(rng, /*n=*/3, /*m=*/0, /*p=*/2);
  f.operating_point.u_mean.resize(0);
  write_model(path("m.h5"), f);
  EXPECT_EQ(raw_dims(path("m.h5"), "/model/B"), (std::vector<hsize_t>{3, 0}));
  const ModelFile back = read_model(path("m.h5"));
  expect_same(f, back);
  EXPECT_EQ(back.model.inputs(), 0);
  EXPECT_EQ(back.model.states(), 3);
}

TEST_F(Hdf5RoundTrip, AttributeExtremesAndUnicode) {
  std::mt19937_64 rng(7);
  ModelFile f = full_model(rng);
  f.attributes = {{"min", std::numeric_limits<std::int64_t>::min()},
                  {"max", std::numeric_limits<std::int64_t>::max()},
                  {"tiny", std::numeric_limits<double>::denorm_min()},
                  {"nan_is_allowed_in_attributes", std::numeric_limits<double>::infinity()},
                  {"empty", std::string()},
                  {"unicode", std::string("Schätzung \xce\xbb")}};
  f.implementation = "réf";
  write_model(path("m.h5"), f);
  expect_same(f, read_model(path("m.h5")));
}

TEST_F(Hdf5RoundTrip, MatricesAreRowMajorAndSamplesAreRowsOnDisk) {
  DatasetFile d;
  Eigen::MatrixXd u(2, 3), y(1, 3);  // m = 2, p = 1, N = 3
  u << 1, 2, 3, 4, 5, 6;             // u(k, t): channel k at sample t
  y << 7, 8, 9;
  d.experiments.push_back({u, y});
  StateSpaceModel t;
  t.A.resize(2, 2);
  t.A << 11, 12, 21, 22;
  t.B = Eigen::MatrixXd::Zero(2, 2);
  t.C.resize(1, 2);
  t.C << 31, 32;
  t.D = Eigen::MatrixXd::Zero(1, 2);
  d.truth = t;
  write_dataset(path("d.h5"), d);
  // (N, m) = (3, 2): row t is sample t.
  EXPECT_EQ(raw_dims(path("d.h5"), "/experiments/000/u"), (std::vector<hsize_t>{3, 2}));
  EXPECT_EQ(raw_doubles(path("d.h5"), "/experiments/000/u"),
            (std::vector<double>{1, 4, 2, 5, 3, 6}));
  EXPECT_EQ(raw_doubles(path("d.h5"), "/truth/A"), (std::vector<double>{11, 12, 21, 22}));
  EXPECT_EQ(raw_dims(path("d.h5"), "/truth/C"), (std::vector<hsize_t>{1, 2}));
}

TEST_F(Hdf5RoundTrip, ExperimentsBeyond999KeepTheirOrder) {
  DatasetFile d;
  for (int j = 0; j < 1001; ++j)
    d.experiments.push_back(
        {Eigen::MatrixXd::Constant(1, 1, j), Eigen::MatrixXd::Constant(1, 1, -j)});
  write_dataset(path("d.h5"), d);
  EXPECT_EQ(raw_doubles(path("d.h5"), "/experiments/1000/u"), (std::vector<double>{1000}));
  const DatasetFile back = read_dataset(path("d.h5"));
  ASSERT_EQ(back.experiments.size(), 1001u);
  for (int j = 0; j < 1001; ++j) ASSERT_EQ(back.experiments[j].u(0, 0), j);
}

TEST_F(Hdf5RoundTrip, UnpaddedExperimentNamesSortNumerically) {
  DatasetFile d;
  for (int j = 0; j < 12; ++j)
    d.experiments.push_back(
        {Eigen::MatrixXd::Constant(1, 2, j), Eigen::MatrixXd::Constant(1, 2, j)});
  write_dataset(path("d.h5"), d);
  for (int j = 0; j < 12; ++j)
    move_link(
        path("d.h5"), "/experiments/" + detail::index_name(j), "/experiments/" + std::to_string(j));
  const DatasetFile back = read_dataset(path("d.h5"));
  ASSERT_EQ(back.experiments.size(), 12u);
  for (int j = 0; j < 12; ++j) EXPECT_EQ(back.experiments[j].u(0, 0), j) << "position " << j;
}

TEST_F(Hdf5RoundTrip, SameContentGivesSameBytes) {
  std::mt19937_64 rng(8);
  const DatasetFile d = full_dataset(rng);
  write_dataset(path("a.h5"), d);
  write_dataset(path("b.h5"), d);
  EXPECT_EQ(file_bytes(path("a.h5")), file_bytes(path("b.h5")));
}

TEST_F(Hdf5RoundTrip, Float32DataIsConverted) {
  std::mt19937_64 rng(9);
  const DatasetFile d = full_dataset(rng);
  write_dataset(path("d.h5"), d);
  put_dataset(path("d.h5"), "/experiments/000/y", {2, 3}, {0.5, 1, 2, 4, 8, 16}, H5T_IEEE_F32BE);
  put_dataset(path("d.h5"), "/experiments/000/u", {2, 2}, {1, 2, 3, 4}, H5T_IEEE_F32LE);
  put_dataset(path("d.h5"), "/experiments/001/u", {27, 2}, std::vector<double>(54, 0.25));
  put_dataset(path("d.h5"), "/experiments/001/y", {27, 3}, std::vector<double>(81, 0.25));
  const DatasetFile back = read_dataset(path("d.h5"));
  Eigen::MatrixXd y(3, 2);
  y << 0.5, 4, 1, 8, 2, 16;
  expect_same(y, back.experiments[0].y, "float32 y");
}

TEST_F(Hdf5RoundTrip, FixedLengthStringsAreRead) {
  std::mt19937_64 rng(10);
  write_dataset(path("d.h5"), full_dataset(rng));
  put_string_attribute(path("d.h5"), "/", "format", "locoid-dataset", 32);
  put_string_attribute(path("d.h5"), "/truth", "generator", "matlab", 16);
  const DatasetFile back = read_dataset(path("d.h5"));
  EXPECT_EQ(std::get<std::string>(back.truth_attributes.at("generator")), "matlab");
}

// --- atomic writes -------------------------------------------------------------------------

using Hdf5AtomicWrite = Hdf5FileTest;

TEST_F(Hdf5AtomicWrite, MissingDirectoryThrowsAndLeavesNothing) {
  std::mt19937_64 rng(11);
  expect_file_error([&] { write_dataset(path("no/such/dir/d.h5"), full_dataset(rng)); },
                    {"no/such/dir/d.h5", "could not create the temporary file", "exists"});
  expect_file_error([&] { write_model(path("missing/m.h5"), full_model(rng)); },
                    {"missing/m.h5", "directory"});
  EXPECT_TRUE(entries().empty());
}

TEST_F(Hdf5AtomicWrite, ExistingFileIsReplacedOnSuccess) {
  std::mt19937_64 rng(12);
  const ModelFile first = full_model(rng), second = full_model(rng, 2, 1, 1);
  write_model(path("m.h5"), first);
  write_model(path("m.h5"), second);
  expect_same(second, read_model(path("m.h5")));
  EXPECT_EQ(entries(), std::vector<std::string>{"m.h5"});
}

TEST_F(Hdf5AtomicWrite, ExistingFileIsKeptWhenValidationFails) {
  std::mt19937_64 rng(13);
  const DatasetFile good = full_dataset(rng);
  write_dataset(path("d.h5"), good);
  DatasetFile bad = good;
  bad.experiments[1].y(2, 5) = std::numeric_limits<double>::quiet_NaN();
  expect_file_error([&] { write_dataset(path("d.h5"), bad); },
                    {"d.h5", "/experiments/001/y", "NaN at [5, 2]", "sample 5, channel 2"});
  expect_same(good, read_dataset(path("d.h5")));
  EXPECT_EQ(entries(), std::vector<std::string>{"d.h5"});
}

TEST_F(Hdf5AtomicWrite, FailedRenameRemovesTheTemporary) {
  // The output is a non-empty directory: everything is written, then the rename fails.
  std::mt19937_64 rng(14);
  fs::create_directories(path("out.h5") / "keep");
  expect_file_error([&] { write_model(path("out.h5"), full_model(rng)); },
                    {"out.h5", "could not rename"});
  EXPECT_EQ(entries(), std::vector<std::string>{"out.h5"});
  EXPECT_TRUE(fs::is_directory(path("out.h5") / "keep"));
}

TEST_F(Hdf5AtomicWrite, ExceptionInsideTheWriterRemovesTheTemporary) {
  std::mt19937_64 rng(15);
  write_model(path("m.h5"), full_model(rng));
  const std::string before = file_bytes(path("m.h5"));
  EXPECT_THROW(detail::write_atomically(path("m.h5"),
                                        [](const detail::Hdf5Node& root) {
                                          detail::write_attribute(root, "x", 1.0);
                                          throw std::runtime_error("interrupted");
                                        }),
               std::runtime_error);
  EXPECT_EQ(file_bytes(path("m.h5")), before);
  EXPECT_EQ(entries(), std::vector<std::string>{"m.h5"});
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0) << "HDF5 objects leaked on throw";
}

}  // namespace
}  // namespace locoid::io::testing
