/// @file
/// One spelling per enumerator. Each enum E that is written or read as text declares, beside E,
///   constexpr std::array<EnumName<E>, N> enum_names(E);
/// listing every enumerator with its one spelling; to_string, the parsers, HDF5 attributes, JSON
/// and the command line all use it, so a file written with one spelling is read back by every
/// reader. The functions below find that table by argument-dependent lookup.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace locoid {

template <class E>
struct EnumName {
  E value;
  const char* name;  ///< a string literal: to_string can return it as const char* or string_view
};

/// ASCII case-insensitive equality (BVH keywords, channel and joint names, Euler orders).
constexpr bool iequals(std::string_view a, std::string_view b) {
  const auto lower = [](char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
  };
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [&](char x, char y) {
           return lower(x) == lower(y);
         });
}

/// The table of E, built once.
template <class E>
inline constexpr auto kEnumNames = enum_names(E{});

/// Whether the table lists each value once and each spelling once (checked where it is used).
template <class E>
constexpr bool enum_names_are_unique() {
  const auto& t = kEnumNames<E>;
  for (std::size_t i = 0; i < t.size(); ++i)
    for (std::size_t j = i + 1; j < t.size(); ++j)
      if (t[i].value == t[j].value || std::string_view(t[i].name) == t[j].name) return false;
  return true;
}

/// The spelling of `value`. A value missing from its table is a bug in locoid (std::logic_error).
template <class E>
constexpr const char* enum_name(E value) {
  static_assert(enum_names_are_unique<E>(), "an enum table repeats a value or a spelling");
  for (const auto& entry : kEnumNames<E>)
    if (entry.value == value) return entry.name;
  throw std::logic_error("enum_name: value " + std::to_string(static_cast<long long>(value)) +
                         " is missing from its table (bug in locoid)");
}

/// The value spelled `text`, exactly or, with `ignore_case`, in any ASCII case; nullopt if none.
template <class E>
constexpr std::optional<E> find_enum(std::string_view text, bool ignore_case = false) {
  for (const auto& entry : kEnumNames<E>)
    if (ignore_case ? iequals(text, entry.name) : text == entry.name) return entry.value;
  return std::nullopt;
}

/// Every spelling of E, comma-separated in table order ("qr, stream, gram, auto").
template <class E>
std::string enum_choices() {
  std::string out;
  for (const auto& entry : kEnumNames<E>)
    out += (out.empty() ? "" : ", ") + std::string(entry.name);
  return out;
}

/// The value spelled exactly `text`; otherwise std::invalid_argument
/// "<what>: expected one of <choices>, got '<text>'". `what` names the field or option.
template <class E>
E parse_enum(std::string_view text, std::string_view what) {
  if (const std::optional<E> value = find_enum<E>(text)) return *value;
  throw std::invalid_argument(std::string(what) + ": expected one of " + enum_choices<E>() +
                              ", got '" + std::string(text) + "'");
}

}  // namespace locoid
