#include "python/arrays.hpp"

#include <vector>

namespace py = pybind11;

namespace locoid::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

std::string size_text(Eigen::Index size, const char* any) {
  return size < 0 ? any : std::to_string(size);
}

/// The object as a C-ordered float64 array of rank `ndim`, or ValueError naming `what`.
py::array_t<double, py::array::c_style | py::array::forcecast> numeric(
    py::handle object, const std::string& what, py::ssize_t ndim, const std::string& expected) {
  const py::array a = py::array::ensure(object);  // null (error cleared) when numpy cannot
  if (!a)
    throw py::value_error(what + ": expected " + expected + ", got " +
                          std::string(py::str(py::type::of(object).attr("__name__"))));
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(what + ": expected a real numeric array (float64), got dtype " +
                          std::string(py::str(a.dtype())) + " (hint: np.asarray(x, dtype=float))");
  if (a.ndim() != ndim)
    throw py::value_error(what + ": expected " + expected + ", got an array of shape " +
                          shape_text(a));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

py::array readonly(py::array a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace

Eigen::MatrixXd samples_from_numpy(py::handle array,
                                   const std::string& what,
                                   Eigen::Index channels) {
  const std::string expected = "a 2-D array (N, " + size_text(channels, "channels") + ")";
  const auto a = numeric(array, what, 2, expected);
  if (channels >= 0 && a.shape(1) != channels)
    throw py::value_error(what + ": expected " + expected + ", got an array of shape " +
                          shape_text(a));
  // (N, c) in C order is c x N in column order: the same bytes.
  return Eigen::Map<const Eigen::MatrixXd>(a.data(), a.shape(1), a.shape(0));
}

Eigen::MatrixXd matrix_from_numpy(py::handle array,
                                  const std::string& what,
                                  Eigen::Index rows,
                                  Eigen::Index cols) {
  const std::string expected =
      "a 2-D array (" + size_text(rows, "rows") + ", " + size_text(cols, "columns") + ")";
  const auto a = numeric(array, what, 2, expected);
  if ((rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols))
    throw py::value_error(what + ": expected " + expected + ", got an array of shape " +
                          shape_text(a));
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
}

Eigen::VectorXd vector_from_numpy(py::handle array, const std::string& what, Eigen::Index size) {
  const std::string expected = "a 1-D array (" + size_text(size, "n") + ",)";
  const auto a = numeric(array, what, 1, expected);
  if (size >= 0 && a.shape(0) != size)
    throw py::value_error(what + ": expected " + expected + ", got an array of shape " +
                          shape_text(a));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

py::array matrix_view(const Eigen::MatrixXd& m, py::handle owner) {
  constexpr auto d = static_cast<py::ssize_t>(sizeof(double));
  return readonly(py::array_t<double>({m.rows(), m.cols()}, {d, d * m.rows()}, m.data(), owner));
}

py::array samples_view(const Eigen::MatrixXd& m, py::handle owner) {
  constexpr auto d = static_cast<py::ssize_t>(sizeof(double));
  return readonly(py::array_t<double>({m.cols(), m.rows()}, {d * m.rows(), d}, m.data(), owner));
}

py::array vector_view(const Eigen::VectorXd& v, py::handle owner) {
  return readonly(
      py::array_t<double>({v.size()}, {static_cast<py::ssize_t>(sizeof(double))}, v.data(), owner));
}

py::array samples_copy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.cols(), m.rows()});
  Eigen::Map<Eigen::MatrixXd>(out.mutable_data(), m.rows(), m.cols()) = m;
  return out;
}

py::array matrix_copy(const Eigen::MatrixXd& m) {
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  py::array_t<double> out({m.rows(), m.cols()});
  Eigen::Map<RowMajor>(out.mutable_data(), m.rows(), m.cols()) = m;
  return out;
}

}  // namespace locoid::python
