#pragma once
/// \file json_number.h
/// \brief Numbers out of configuration files, range-checked before any conversion (issue 30).
///
/// nlohmann's get<int>() of 1e300 is a float-cast overflow (undefined behaviour: UBSan), of 2.9 is
/// 2 and of 4294967298 is 2. Every numeric field of every configuration file (models, rules,
/// detectors, odometry, attitude, specs) is read through here instead: a value that is not a
/// number, not whole where a whole number is needed, or outside the field's type is refused with
/// the field's name and the value as written.

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace pcl_terrain::io {

/// \brief A configuration value that cannot be the number its field needs; what() names the field.
class JsonNumberError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// \brief \a value as a T (an integer or floating-point type), checked first: a number, finite,
/// within T's range, and whole for integer types (2.0 is 2; 2.9 and 4294967298 for a 32-bit field
/// are refused). \throws JsonNumberError "'<name>' must be a whole number from L to H (is 2.9)"
template <typename T>
T jsonNumber(const nlohmann::json& value, const std::string& name) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "a number type");
  using L = std::numeric_limits<T>;
  const auto fail = [&](const std::string& need) {
    return JsonNumberError("'" + name + "' must be " + need + " (is " + value.dump().substr(0, 40) +
                           ")");
  };
  if (!value.is_number()) throw fail("a number");
  if constexpr (std::is_floating_point_v<T>) {
    const double v = value.get<double>();
    // A finite double beyond float's range is out of range, not "infinite".
    if (!std::isfinite(v) || v < static_cast<double>(L::lowest()) ||
        v > static_cast<double>(L::max())) {
      char bound[32];
      std::snprintf(bound, sizeof(bound), "%g", static_cast<double>(L::max()));
      throw fail(std::string("a finite number in range (within +-") + bound + ")");
    }
    return static_cast<T>(v);
  } else {
    const std::string range =
        "a whole number from " + std::to_string(L::min()) + " to " + std::to_string(L::max());
    if (value.is_number_unsigned()) {
      const auto v = value.get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(L::max())) throw fail(range);
      return static_cast<T>(v);
    }
    if (value.is_number_integer()) {
      const auto v = value.get<std::int64_t>();
      if ((std::is_unsigned_v<T> && v < 0) ||
          (!std::is_unsigned_v<T> &&
           (v < static_cast<std::int64_t>(L::min()) || v > static_cast<std::int64_t>(L::max()))))
        throw fail(range);
      return static_cast<T>(v);
    }
    const double v = value.get<double>();
    // Compared in double before the cast: the bounds are exact powers of two (or zero) there.
    const double lo = static_cast<double>(L::min());
    const double hi = std::ldexp(1.0, L::digits);  // L::max() + 1
    if (!(v >= lo && v < hi) || std::floor(v) != v) throw fail(range);
    return static_cast<T>(v);
  }
}

/// \brief out = jsonNumber<T>(j[key], key) for numeric fields, j[key].get_to(out) for others;
/// nothing if \a j has no \a key (the field keeps its default).
template <typename T>
void readField(const nlohmann::json& j, const char* key, T& out) {
  if (!j.contains(key)) return;
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
    out = jsonNumber<T>(j.at(key), key);
  else
    j.at(key).get_to(out);
}

}  // namespace pcl_terrain::io
