/// @file
/// Keyword arguments onto the C++ option structs the commands fill (cli/*_command.hpp), so that
/// a Python keyword and the command's flag are checked by the same code and fail with the same
/// message. A keyword of the wrong Python type, or one the function does not know, is a
/// TypeError naming it and the accepted ones.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace locoid::python {

class Keywords {
 public:
  Keywords(pybind11::kwargs kwargs, std::string function)
      : kwargs_(std::move(kwargs)), function_(std::move(function)) {}

  /// field = kwargs[name] when given and not None.
  template <class T>
  void take(const char* name, T& field) {
    accepted_.push_back(name);
    if (!kwargs_.contains(name) || kwargs_[name].is_none()) return;
    try {
      field = kwargs_[name].cast<T>();
    } catch (const pybind11::cast_error&) {
      throw pybind11::type_error(function_ + ": " + name + ": expected " + type_name<T>() +
                                 ", got " + held_type(name));
    }
  }

  /// A positive integer, "auto" or None (auto) as the command's spelling of --order/--block-rows.
  void take_count(const char* name, std::string& field) {
    accepted_.push_back(name);
    if (!kwargs_.contains(name) || kwargs_[name].is_none()) return;
    const pybind11::object value = kwargs_[name];
    if (pybind11::isinstance<pybind11::bool_>(value) ||
        !(pybind11::isinstance<pybind11::int_>(value) ||
          pybind11::isinstance<pybind11::str>(value)))
      throw pybind11::type_error(function_ + ": " + name +
                                 ": expected a positive int, 'auto' or None, got " +
                                 held_type(name));
    field = pybind11::str(value);
  }

  /// Throws TypeError for any keyword that no take() asked for.
  void finish() const {
    for (const auto& item : kwargs_) {
      const std::string key = pybind11::str(item.first);
      bool known = false;
      for (const std::string& a : accepted_) known = known || a == key;
      if (known) continue;
      std::string list;
      for (const std::string& a : accepted_) list += (list.empty() ? "" : ", ") + a;
      throw pybind11::type_error(function_ + ": unexpected keyword '" + key +
                                 "' (accepted: " + list + ")");
    }
  }

 private:
  template <class T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, bool>)
      return "bool";
    else if constexpr (std::is_integral_v<T>)
      return "int";
    else if constexpr (std::is_floating_point_v<T>)
      return "float";
    else
      return "str";
  }
  std::string held_type(const char* name) const {
    return pybind11::str(pybind11::type::of(kwargs_[name]).attr("__name__"));
  }

  pybind11::kwargs kwargs_;
  std::string function_;
  std::vector<std::string> accepted_;
};

}  // namespace locoid::python
