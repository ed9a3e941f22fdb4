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
#include <type_traits>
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

/// \brief An enum's names with what they are of, for messages, and the name of a value the table
/// lacks. Made by makeEnumNames() in the one function `constexpr auto enumNameTable(Enum)` that
/// each named enum declares beside itself, where argument-dependent lookup finds it.
template <typename Enum, std::size_t N>
struct EnumNameTable {
  const char* what;           ///< \brief what the names are of ("filter bank"), for messages
  const char* fallback;       ///< \brief the name of a value the table lacks
  EnumName<Enum> entries[N];  ///< \brief the values and their names, in the order messages list
};

/// \brief The table of an enum whose values are 0, 1, 2, ... in declaration order:
/// makeEnumNames<Enum>("what", "fallback", {"name of value 0", "name of value 1", ...}), the names
/// in the order the enum declares its values (each module's name tests pin value and name).
template <typename Enum, std::size_t N>
constexpr EnumNameTable<Enum, N> makeEnumNames(const char* what, const char* fallback,
                                               const char* const (&names)[N]) {
  EnumNameTable<Enum, N> table{what, fallback, {}};
  for (std::size_t i = 0; i < N; ++i) table.entries[i] = {static_cast<Enum>(i), names[i]};
  return table;
}

/// \brief True for an enum that declares its enumNameTable().
template <typename Enum, typename = void>
struct HasEnumNames : std::false_type {};
template <typename Enum>
struct HasEnumNames<Enum, std::void_t<decltype(enumNameTable(Enum{}))>> : std::true_type {};

/// \brief The name of value (its table's fallback for a value the table lacks). Calls find it by
/// the enum's type, also for the enums of sim and texton (the using-declarations at the end).
template <typename Enum, typename = std::enable_if_t<HasEnumNames<Enum>::value>>
constexpr const char* toString(Enum value) {
  constexpr auto table = enumNameTable(Enum{});
  return enumName(table.entries, value, table.fallback);
}

/// \brief The value called name, or nullopt.
template <typename Enum>
std::optional<Enum> fromString(std::string_view name) {
  static constexpr auto table = enumNameTable(Enum{});
  return enumFromName(table.entries, name);
}

/// \brief The value called name; throws std::invalid_argument "unknown WHAT 'NAME' (a, b, c)".
template <typename Enum>
Enum fromStringOrThrow(const std::string& name) {
  static constexpr auto table = enumNameTable(Enum{});
  return enumFromNameOrThrow(table.entries, name, table.what);
}

/// \brief Every name in table order, for option checks (CLI::IsMember) and bindings.
template <typename Enum>
std::vector<std::string> enumNames() {
  static constexpr auto table = enumNameTable(Enum{});
  return enumNames(table.entries);
}

/// \brief Every name in table order, separated by separator, for messages ("a, b, c").
template <typename Enum>
std::string enumNameList(std::string_view separator = ", ") {
  static constexpr auto table = enumNameTable(Enum{});
  return enumNameList(table.entries, separator);
}

// The modules with namespaces of their own keep named enums there: argument-dependent lookup finds
// toString() for them from any namespace through these declarations. (fromString<E>() and the
// others take E explicitly, which C++17 looks up by name only: call them as pcl_terrain::...)
namespace sim {
using pcl_terrain::toString;
}
namespace texton {
using pcl_terrain::toString;
}

}  // namespace pcl_terrain
