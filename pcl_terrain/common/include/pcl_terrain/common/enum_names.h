#pragma once
/// \file enum_names.h
/// \brief The names an enum is written and read by (JSON fields, tool options, messages), kept in
/// one table per enum: the name of a value, the value of a name and the list of names a message
/// offers all come from the same entries, so they cannot drift apart.
///
/// A table gives up the compiler's -Wswitch warning for a new enum value; the round-trip tests of
/// each module (every value has a name that reads back as itself) take its place.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace pcl_terrain {

/// \brief One enum value and its name.
template <typename Enum>
struct EnumName {
  Enum value;        ///< \brief the value
  const char* name;  ///< \brief its name in files, options and messages
};

/// \brief The name of value in table, or fallback if the table lacks it.
template <typename Enum, std::size_t N>
constexpr const char* enumName(const EnumName<Enum> (&table)[N], Enum value, const char* fallback) {
  for (const EnumName<Enum>& e : table)
    if (e.value == value) return e.name;
  return fallback;
}

/// \brief The value called name in table, or nullopt.
template <typename Enum, std::size_t N>
std::optional<Enum> enumFromName(const EnumName<Enum> (&table)[N], std::string_view name) {
  for (const EnumName<Enum>& e : table)
    if (name == e.name) return e.value;
  return std::nullopt;
}

/// \brief The names in table order, separated by separator, for messages ("a, b, c").
template <typename Enum, std::size_t N>
std::string enumNameList(const EnumName<Enum> (&table)[N], std::string_view separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += separator;
    out += table[i].name;
  }
  return out;
}

/// \brief The names in table order, for option checks (CLI::IsMember) and bindings.
template <typename Enum, std::size_t N>
std::vector<std::string> enumNames(const EnumName<Enum> (&table)[N]) {
  std::vector<std::string> out;
  out.reserve(N);
  for (const EnumName<Enum>& e : table) out.emplace_back(e.name);
  return out;
}

/// \brief The value called name in table; throws std::invalid_argument "unknown WHAT 'NAME' (a, b,
/// c)" otherwise (WHAT: what the names are of, e.g. "filter bank").
template <typename Enum, std::size_t N>
Enum enumFromNameOrThrow(const EnumName<Enum> (&table)[N], const std::string& name,
                         const std::string& what) {
  if (const std::optional<Enum> v = enumFromName(table, name)) return *v;
  throw std::invalid_argument("unknown " + what + " '" + name + "' (" + enumNameList(table) + ")");
}

}  // namespace pcl_terrain
