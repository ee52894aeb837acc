/// @file
/// Keyword arguments onto the fields of the app/ requests the commands fill too, so that a Python
/// keyword and the command's flag are checked by the same code (app/) and fail with the same
/// message. A keyword of the wrong Python type, or one the function does not know, is a
/// TypeError naming it and the accepted ones.
#pragma once

#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "app/option_values.hpp"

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

  /// A positive integer, "auto" or None (auto: 0), checked as the flag `option` (--order,
  /// --block-rows) is (app/option_values.hpp).
  void take_count(const char* name, const std::string& option, Eigen::Index& field) {
    accepted_.push_back(name);
    if (!kwargs_.contains(name) || kwargs_[name].is_none()) return;
    const pybind11::object value = kwargs_[name];
    if (pybind11::isinstance<pybind11::bool_>(value) ||
        !(pybind11::isinstance<pybind11::int_>(value) ||
          pybind11::isinstance<pybind11::str>(value)))
      throw pybind11::type_error(function_ + ": " + name +
                                 ": expected a positive int, 'auto' or None, got " +
                                 held_type(name));
    if (pybind11::isinstance<pybind11::int_>(value)) {
      try {
        field = app::positive_count(value.cast<long long>(), option);
        return;
      } catch (const pybind11::cast_error&) {  // too large for a long long: as its spelling
      }
    }
    field = app::parse_order(pybind11::str(value), option);  // "auto" or a count's spelling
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
