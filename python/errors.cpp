/// @file
/// C++ exceptions as the exceptions of locoid.errors, with the messages the command prints
/// (cli/main.cpp): io::FileError -> FileError, std::invalid_argument -> DataError (also a
/// ValueError), a bug in locoid (suite::is_internal_error, the CLI's exit code 3) -> InternalError
/// "internal error: ... (please report)", any other std::exception -> Error. pybind11's own
/// exceptions (ValueError and TypeError from argument checks, a Python error passing through)
/// are left to pybind11.

#include <exception>
#include <stdexcept>

#include "python/bindings.hpp"
#include "reference/io/file_error.hpp"
#include "suite/runner.hpp"

namespace py = pybind11;

namespace locoid::python {
namespace {

void raise(const char* name, const std::string& message) {
  const py::object type = py::module_::import("locoid.errors").attr(name);
  PyErr_SetString(type.ptr(), message.c_str());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::builtin_exception&) {
      throw;
    } catch (const py::error_already_set&) {
      throw;
    } catch (const io::FileError& e) {
      raise("FileError", e.what());
    } catch (const std::invalid_argument& e) {
      raise("DataError", e.what());
    } catch (const std::exception& e) {
      if (suite::is_internal_error(e))
        raise("InternalError", std::string("internal error: ") + e.what() + " (please report)");
      else
        raise("Error", e.what());
    }
  });
}

}  // namespace locoid::python
