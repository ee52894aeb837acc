// Every malformed input gets a FileError naming the file, the path inside it and what was
// expected. Each test starts from a valid file and introduces one defect with the HDF5 C API.
#include <fstream>
#include <limits>

#include "tests/reference/io/hdf5_test_support.hpp"

namespace locoid::io::testing {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// m = 2, p = 3, n = 4; /experiments/000 (N = 20, with x0) and /experiments/001 (N = 27).
class Hdf5BadDataset : public Hdf5FileTest {
 protected:
  void SetUp() override {
    Hdf5FileTest::SetUp();
    std::mt19937_64 rng(21);
    write_dataset(file(), full_dataset(rng));
  }
  fs::path file() const { return path("data.h5"); }
  void expect_error(const std::vector<std::string>& parts) const {
    std::vector<std::string> all = parts;
    all.push_back(file().string());
    expect_file_error([this] { read_dataset(file()); }, all);
  }
};

TEST_F(Hdf5BadDataset, MissingExperimentsGroup) {
  delete_link(file(), "/experiments");
  expect_error({": /experiments: missing a group", "hint:"});
}

TEST_F(Hdf5BadDataset, ExperimentsIsADataset) {
  delete_link(file(), "/experiments");
  put_dataset(file(), "/experiments", {2}, {1, 2});
  expect_error({"/experiments: expected a group, found a dataset"});
}

TEST_F(Hdf5BadDataset, NoExperiments) {
  delete_link(file(), "/experiments/000");
  delete_link(file(), "/experiments/001");
  expect_error({"/experiments: expected at least one experiment", "found none"});
}

TEST_F(Hdf5BadDataset, MissingY) {
  delete_link(file(), "/experiments/001/y");
  expect_error({"/experiments/001/y: missing a dataset"});
}

TEST_F(Hdf5BadDataset, MissingUEvenWithoutInputs) {
  delete_link(file(), "/experiments/000/u");
  expect_error({"/experiments/000/u: missing a dataset", "(N, m)"});
}

TEST_F(Hdf5BadDataset, ExperimentIsADataset) {
  delete_link(file(), "/experiments/001");
  put_dataset(file(), "/experiments/001", {2}, {1, 2});
  expect_error({"/experiments/001: expected a group, found a dataset"});
}

TEST_F(Hdf5BadDataset, UIsOneDimensional) {
  put_dataset(file(), "/experiments/000/u", {20}, std::vector<double>(20, 1.0));
  expect_error({"/experiments/000/u", "expected a 2-D array (N, m)", "1-D array of shape (20,)"});
}

TEST_F(Hdf5BadDataset, YIsThreeDimensional) {
  put_dataset(file(), "/experiments/001/y", {27, 3, 1}, std::vector<double>(81, 1.0));
  expect_error({"/experiments/001/y", "expected a 2-D array (N, p)", "(27, 3, 1)"});
}

TEST_F(Hdf5BadDataset, UIsScalar) {
  put_dataset(file(), "/experiments/000/u", {}, {1.0});
  expect_error({"/experiments/000/u", "0-D array"});
}

TEST_F(Hdf5BadDataset, IntegerSamples) {
  put_dataset(file(), "/experiments/000/y", {20, 3}, std::vector<double>(60, 3.0), H5T_STD_I32LE);
  expect_error(
      {"/experiments/000/y", "expected floating-point values", "found integers", "float64"});
}

TEST_F(Hdf5BadDataset, StringSamples) {
  edit_file(file(), [](hid_t f) {
    ASSERT_GE(H5Ldelete(f, "/experiments/000/u", H5P_DEFAULT), 0);
    Hdf5Handle type = detail::datatype_handle(H5Tcopy(H5T_C_S1));
    H5Tset_size(type.get(), 4);
    Hdf5Handle space = detail::dataspace_handle(H5Screate(H5S_SCALAR));
    Hdf5Handle d = detail::dataset_handle(H5Dcreate2(
        f, "/experiments/000/u", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_TRUE(d.valid());
  });
  expect_error({"/experiments/000/u", "found strings"});
}

TEST_F(Hdf5BadDataset, DifferentInputCount) {
  put_dataset(file(), "/experiments/001/u", {27, 3}, std::vector<double>(81, 0.0));
  expect_error(
      {"/experiments/001/u", "expected 2 columns (m, as in /experiments/000/u)", "(27, 3)"});
}

TEST_F(Hdf5BadDataset, DifferentOutputCount) {
  put_dataset(file(), "/experiments/001/y", {27, 1}, std::vector<double>(27, 0.0));
  expect_error(
      {"/experiments/001/y", "expected 3 columns (p, as in /experiments/000/y)", "(27, 1)"});
}

TEST_F(Hdf5BadDataset, SampleCountsOfUAndYDiffer) {
  put_dataset(file(), "/experiments/001/u", {26, 2}, std::vector<double>(52, 0.0));
  expect_error({"/experiments/001/u", "expected 27 rows", "found shape (26, 2)", "same N"});
}

TEST_F(Hdf5BadDataset, TransposedY) {
  put_dataset(file(), "/experiments/000/y", {3, 20}, std::vector<double>(60, 0.0));
  expect_error({"/experiments/000/u", "expected 3 rows"});
}

TEST_F(Hdf5BadDataset, NoOutputs) {
  put_dataset(file(), "/experiments/000/y", {20, 0}, {});
  expect_error({"/experiments/000/y", "at least one output column", "(20, 0)"});
}

TEST_F(Hdf5BadDataset, NoSamples) {
  put_dataset(file(), "/experiments/000/y", {0, 3}, {});
  put_dataset(file(), "/experiments/000/u", {0, 2}, {});
  expect_error({"/experiments/000/y", "at least one sample", "(0, 3)"});
}

TEST_F(Hdf5BadDataset, NaNInY) {
  std::vector<double> y(81, 0.0);
  y[5 * 3 + 1] = kNaN;
  put_dataset(file(), "/experiments/001/y", {27, 3}, y);
  expect_error({"/experiments/001/y", "NaN at [5, 1]", "sample 5, channel 1"});
}

TEST_F(Hdf5BadDataset, InfInU) {
  std::vector<double> u(40, 0.0);
  u[39] = -kInf;
  put_dataset(file(), "/experiments/000/u", {20, 2}, u);
  expect_error({"/experiments/000/u", "Inf at [19, 1]"});
}

TEST_F(Hdf5BadDataset, NaNInX0) {
  put_dataset(file(), "/experiments/000/x0", {4}, {0, 0, kNaN, 0});
  expect_error({"/experiments/000/x0", "NaN at [2]"});
}

TEST_F(Hdf5BadDataset, X0SizeDisagreesWithTruth) {
  put_dataset(file(), "/experiments/000/x0", {3}, {0, 0, 0});
  expect_error({"/experiments/000/x0", "expected shape (4,) (n, as in /truth/A)", "found (3,)"});
}

TEST_F(Hdf5BadDataset, X0IsTwoDimensional) {
  put_dataset(file(), "/experiments/000/x0", {4, 1}, {0, 0, 0, 0});
  expect_error({"/experiments/000/x0", "expected a 1-D array (n,)", "(4, 1)"});
}

TEST_F(Hdf5BadDataset, X0SizesDisagreeWithoutTruth) {
  delete_link(file(), "/truth");
  put_dataset(file(), "/experiments/001/x0", {5}, {0, 0, 0, 0, 0});
  expect_error({"/experiments/001/x0", "expected shape (4,) (n, as in /experiments/000/x0)"});
}

TEST_F(Hdf5BadDataset, TruthANotSquare) {
  put_dataset(file(), "/truth/A", {4, 3}, std::vector<double>(12, 0.0));
  expect_error({"/truth/A", "expected a square (n, n) array", "(4, 3)"});
}

TEST_F(Hdf5BadDataset, TruthBInconsistentWithInputs) {
  put_dataset(file(), "/truth/B", {4, 3}, std::vector<double>(12, 0.0));
  expect_error({"/truth/B", "(n, m) = (4, 2)", "m from /experiments/000/u", "found (4, 3)"});
}

TEST_F(Hdf5BadDataset, TruthCInconsistentWithOutputs) {
  put_dataset(file(), "/truth/C", {2, 4}, std::vector<double>(8, 0.0));
  expect_error({"/truth/C", "(p, n) = (3, 4)", "found (2, 4)"});
}

TEST_F(Hdf5BadDataset, TruthDTransposed) {
  put_dataset(file(), "/truth/D", {2, 3}, std::vector<double>(6, 0.0));
  expect_error({"/truth/D", "(p, m) = (3, 2)", "found (2, 3)"});
}

TEST_F(Hdf5BadDataset, TruthMissingD) {
  delete_link(file(), "/truth/D");
  expect_error({"/truth/D: missing a dataset"});
}

TEST_F(Hdf5BadDataset, InfInTruthA) {
  std::vector<double> A(16, 0.0);
  A[1 * 4 + 2] = kInf;
  put_dataset(file(), "/truth/A", {4, 4}, A);
  expect_error({"/truth/A", "Inf at [1, 2]"});
}

// Unknown attributes of any type are ignored (the contract says unknown members are), so files
// of other writers load; known attributes keep their type checks.
TEST_F(Hdf5BadDataset, UnknownArrayAttributeIsIgnored) {
  const double values[3] = {1, 2, 3};
  put_attribute(file(), "/truth", "poles", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values, 3);
  const DatasetFile back = read_dataset(file());
  EXPECT_EQ(back.truth_attributes.count("poles"), 0u);
}

TEST_F(Hdf5BadDataset, UnknownHugeUnsignedAttributeIsIgnored) {
  const std::uint64_t big = std::numeric_limits<std::uint64_t>::max();
  put_attribute(file(), "/truth", "seed", H5T_STD_U64LE, H5T_NATIVE_UINT64, &big);
  EXPECT_EQ(read_dataset(file()).truth_attributes.count("seed"), 0u);
}

// h5py stores numpy bool as an enum {FALSE = 0, TRUE = 1}: it reads as the integer flag 1.
TEST_F(Hdf5BadDataset, NumpyBoolAttributeReadsAsAFlag) {
  edit_file(file(), [](hid_t f) {
    Hdf5Handle type = detail::datatype_handle(H5Tenum_create(H5T_NATIVE_INT8));
    const std::int8_t no = 0, yes = 1;
    H5Tenum_insert(type.get(), "FALSE", &no);
    H5Tenum_insert(type.get(), "TRUE", &yes);
    Hdf5Handle space = detail::dataspace_handle(H5Screate(H5S_SCALAR));
    Hdf5Handle a = detail::attribute_handle(H5Acreate_by_name(
        f, "/truth", "noisy", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    ASSERT_TRUE(a.valid());
    ASSERT_GE(H5Awrite(a.get(), type.get(), &yes), 0);
  });
  const DatasetFile back = read_dataset(file());
  ASSERT_EQ(back.truth_attributes.count("noisy"), 1u);
  EXPECT_EQ(std::get<std::int64_t>(back.truth_attributes.at("noisy")), 1);
}

TEST_F(Hdf5BadDataset, KnownAttributeAsAnArrayIsRefused) {
  const std::int64_t versions[2] = {1, 1};
  remove_attribute(file(), "/", "version");
  put_attribute(file(), "/", "version", H5T_STD_I64LE, H5T_NATIVE_INT64, versions, 2);
  expect_error({"attribute \"version\" of /", "expected a scalar", "array of 2"});
}

TEST_F(Hdf5BadDataset, ExperimentNameNotAnIndex) {
  move_link(file(), "/experiments/001", "/experiments/second");
  expect_error({"/experiments/second", "decimal experiment index", "\"second\""});
}

TEST_F(Hdf5BadDataset, NegativeLookingExperimentName) {
  move_link(file(), "/experiments/001", "/experiments/-1");
  expect_error({"/experiments/-1", "decimal"});
}

TEST_F(Hdf5BadDataset, GapInExperimentIndices) {
  move_link(file(), "/experiments/001", "/experiments/002");
  expect_error({"/experiments/002", "expected experiment 001 next, found 002", "without gaps"});
}

TEST_F(Hdf5BadDataset, ExperimentsNotStartingAtZero) {
  move_link(file(), "/experiments/001", "/experiments/002");
  move_link(file(), "/experiments/000", "/experiments/001");
  expect_error({"/experiments/001", "expected experiment 000 next, found 001"});
}

TEST_F(Hdf5BadDataset, DuplicateExperimentIndex) {
  hard_link(file(), "/experiments/001", "/experiments/1");
  expect_error({"duplicate experiment index", "\"001\" and \"1\""});
}

TEST_F(Hdf5BadDataset, WrongFormat) {
  put_string_attribute(file(), "/", "format", "something-else");
  expect_error({"attribute \"format\" of /",
                "expected \"locoid-dataset\", found \"something-else\"",
                "f.attrs['format'] = 'locoid-dataset'"});
}

TEST_F(Hdf5BadDataset, ModelFileGivenAsDataset) {
  std::mt19937_64 rng(22);
  write_model(file(), full_model(rng));
  expect_error({"found \"locoid-model\"", "this is a locoid-model file"});
}

TEST_F(Hdf5BadDataset, MissingFormat) {
  remove_attribute(file(), "/", "format");
  expect_error({"attribute \"format\" of /", "missing", "\"locoid-dataset\""});
}

TEST_F(Hdf5BadDataset, NumericFormat) {
  put_int_attribute(file(), "/", "format", 1);
  expect_error({"attribute \"format\" of /", "expected a string, found a number"});
}

TEST_F(Hdf5BadDataset, NewerVersion) {
  put_int_attribute(file(), "/", "version", 2);
  expect_error({"attribute \"version\" of /", "expected version 1, found version 2", "newer"});
}

TEST_F(Hdf5BadDataset, FloatVersion) {
  put_double_attribute(file(), "/", "version", 1.0);
  expect_error({"attribute \"version\" of /", "expected the integer 1, found a float"});
}

TEST_F(Hdf5BadDataset, MissingVersion) {
  remove_attribute(file(), "/", "version");
  expect_error({"attribute \"version\" of /", "missing; expected the integer 1"});
}

TEST_F(Hdf5BadDataset, StringDt) {
  put_string_attribute(file(), "/", "dt", "10 ms");
  expect_error({"attribute \"dt\" of /", "expected a number, found the string \"10 ms\""});
}

TEST_F(Hdf5BadDataset, NegativeDt) {
  put_double_attribute(file(), "/", "dt", -0.01);
  expect_error({"attribute \"dt\" of /", "positive sampling time"});
}

TEST_F(Hdf5BadDataset, IntegerDtIsAccepted) {
  put_int_attribute(file(), "/", "dt", 2);
  EXPECT_EQ(read_dataset(file()).dt, 2.0);
}

TEST_F(Hdf5BadDataset, DanglingSoftLink) {
  delete_link(file(), "/experiments/001/y");
  edit_file(file(), [](hid_t f) {
    ASSERT_GE(H5Lcreate_soft("/nowhere", f, "/experiments/001/y", H5P_DEFAULT, H5P_DEFAULT), 0);
  });
  expect_error({"/experiments/001/y", "could not open it", "link"});
}

// --- files that are not locoid files at all ------------------------------------------------

using Hdf5NotAFile = Hdf5FileTest;

TEST_F(Hdf5NotAFile, MissingFile) {
  expect_file_error([&] { read_dataset(path("absent.h5")); },
                    {path("absent.h5").string(), "no such file", "locoid dataset file"});
  expect_file_error([&] { read_model(path("absent.h5")); }, {"no such file", "locoid model file"});
}

TEST_F(Hdf5NotAFile, Directory) {
  expect_file_error([&] { read_model(dir_); }, {"found a directory"});
}

TEST_F(Hdf5NotAFile, TextFile) {
  std::ofstream(path("data.csv")) << "t,u,y\n0,1,2\n";
  expect_file_error([&] { read_dataset(path("data.csv")); },
                    {path("data.csv").string(), "without the HDF5 signature", "h5py"});
}

TEST_F(Hdf5NotAFile, EmptyFile) {
  std::ofstream(path("empty.h5")).flush();
  expect_file_error([&] { read_dataset(path("empty.h5")); }, {path("empty.h5").string(), "HDF5"});
}

TEST_F(Hdf5NotAFile, TruncatedFile) {
  std::mt19937_64 rng(23);
  write_dataset(path("full.h5"), full_dataset(rng));
  const auto size = fs::file_size(path("full.h5"));
  fs::copy_file(path("full.h5"), path("cut.h5"));
  fs::resize_file(path("cut.h5"), size / 2);
  expect_file_error([&] { read_dataset(path("cut.h5")); }, {path("cut.h5").string()});
}

// --- model files ---------------------------------------------------------------------------

// n = 4, m = 2, p = 3, x0 for two experiments, singular values, operating point.
class Hdf5BadModel : public Hdf5FileTest {
 protected:
  void SetUp() override {
    Hdf5FileTest::SetUp();
    std::mt19937_64 rng(31);
    write_model(file(), full_model(rng));
  }
  fs::path file() const { return path("model.h5"); }
  void expect_error(const std::vector<std::string>& parts) const {
    std::vector<std::string> all = parts;
    all.push_back(file().string());
    expect_file_error([this] { read_model(file()); }, all);
  }
};

TEST_F(Hdf5BadModel, DatasetFileGivenAsModel) {
  std::mt19937_64 rng(32);
  write_dataset(file(), full_dataset(rng));
  expect_error({"expected \"locoid-model\", found \"locoid-dataset\"", "argument order"});
}

TEST_F(Hdf5BadModel, MissingImplementation) {
  remove_attribute(file(), "/", "implementation");
  expect_error({"attribute \"implementation\" of /", "missing; expected a string"});
}

TEST_F(Hdf5BadModel, EmptyImplementation) {
  put_string_attribute(file(), "/", "implementation", "");
  expect_error({"attribute \"implementation\" of /", "empty string"});
}

TEST_F(Hdf5BadModel, MissingSeconds) {
  remove_attribute(file(), "/", "seconds");
  expect_error({"attribute \"seconds\" of /", "missing", "wall time"});
}

TEST_F(Hdf5BadModel, NegativeSeconds) {
  put_double_attribute(file(), "/", "seconds", -1);
  expect_error({"attribute \"seconds\" of /", "non-negative"});
}

TEST_F(Hdf5BadModel, MissingModelGroup) {
  delete_link(file(), "/model");
  expect_error({"/model: missing a group", "/model/A"});
}

TEST_F(Hdf5BadModel, MissingC) {
  delete_link(file(), "/model/C");
  expect_error({"/model/C: missing a dataset"});
}

TEST_F(Hdf5BadModel, BAndDDisagreeOnInputs) {
  put_dataset(file(), "/model/D", {3, 1}, {0, 0, 0});
  expect_error({"/model/D", "(p, m) = (3, 2)", "m from /model/B", "found (3, 1)"});
}

TEST_F(Hdf5BadModel, BHasWrongRowCount) {
  put_dataset(file(), "/model/B", {3, 2}, std::vector<double>(6, 0.0));
  expect_error({"/model/B", "(n, m) = (4, 2)", "n from /model/A"});
}

TEST_F(Hdf5BadModel, NaNInA) {
  std::vector<double> A(16, 0.0);
  A[0] = kNaN;
  put_dataset(file(), "/model/A", {4, 4}, A);
  expect_error({"/model/A", "NaN at [0, 0]"});
}

TEST_F(Hdf5BadModel, X0WrongSize) {
  put_dataset(file(), "/model/x0/001", {5}, {0, 0, 0, 0, 0});
  expect_error({"/model/x0/001", "expected shape (4,)", "found (5,)"});
}

TEST_F(Hdf5BadModel, X0Gap) {
  move_link(file(), "/model/x0/001", "/model/x0/003");
  expect_error({"/model/x0/003", "expected experiment 001 next"});
}

TEST_F(Hdf5BadModel, NegativeSingularValue) {
  put_dataset(file(), "/model/singular_values", {3}, {3, 2, -1});
  expect_error({"/model/singular_values", "non-negative", "at [2]"});
}

TEST_F(Hdf5BadModel, SingularValuesAsMatrix) {
  put_dataset(file(), "/model/singular_values", {3, 1}, {3, 2, 1});
  expect_error({"/model/singular_values", "expected a 1-D array"});
}

TEST_F(Hdf5BadModel, OperatingPointWrongSize) {
  put_dataset(file(), "/model/operating_point/y_mean", {2}, {0, 0});
  expect_error({"/model/operating_point/y_mean", "expected shape (3,) (p, as in /model/C)"});
}

TEST_F(Hdf5BadModel, OptionalPartsMayBeAbsent) {
  delete_link(file(), "/model/x0");
  delete_link(file(), "/model/singular_values");
  delete_link(file(), "/model/operating_point");
  const ModelFile back = read_model(file());
  EXPECT_TRUE(back.x0.empty());
  EXPECT_EQ(back.singular_values.size(), 0);
  EXPECT_EQ(back.operating_point.y_mean.size(), 0);
}

// --- writes check the same contract, before touching the disk -------------------------------

using Hdf5BadWrite = Hdf5FileTest;

TEST_F(Hdf5BadWrite, InconsistentInputs) {
  std::mt19937_64 rng(41);
  DatasetFile d = full_dataset(rng);
  d.experiments[1].u = random_matrix(rng, 3, 27);
  expect_file_error([&] { write_dataset(path("d.h5"), d); },
                    {"d.h5", "/experiments/001/u", "expected 2 columns"});
  EXPECT_TRUE(entries().empty());
}

TEST_F(Hdf5BadWrite, X0EntriesMustMatchExperiments) {
  std::mt19937_64 rng(42);
  DatasetFile d = full_dataset(rng);
  d.x0.pop_back();
  expect_file_error([&] { write_dataset(path("d.h5"), d); },
                    {"/experiments", "one x0 entry per experiment (2) or none, found 1"});
}

TEST_F(Hdf5BadWrite, InconsistentModel) {
  std::mt19937_64 rng(43);
  ModelFile f = full_model(rng);
  f.model.C = random_matrix(rng, 3, 5);
  expect_file_error([&] { write_model(path("m.h5"), f); }, {"/model/C", "(p, n) = (3, 4)"});
  f = full_model(rng);
  f.x0[1] = random_matrix(rng, 2, 1).col(0);
  expect_file_error([&] { write_model(path("m.h5"), f); }, {"/model/x0/001", "(4,)"});
  f = full_model(rng);
  f.attributes[""] = 1.0;
  expect_file_error([&] { write_model(path("m.h5"), f); }, {"/model", "empty name"});
  EXPECT_TRUE(entries().empty());
}

}  // namespace
}  // namespace locoid::io::testing
