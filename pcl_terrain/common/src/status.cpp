#include "pcl_terrain/common/status.h"

#include <cstddef>
#include <iterator>

namespace pcl_terrain {

const char* toString(Status status) {
  static constexpr const char* kNames[] = {"ok", "insufficient_data", "error"};  // in enum order
  const auto i = static_cast<std::size_t>(status);
  return i < std::size(kNames) ? kNames[i] : "error";
}

std::optional<Status> statusFromString(const std::string& name) {
  for (Status s : {Status::Ok, Status::InsufficientData, Status::Error})
    if (name == toString(s)) return s;
  return std::nullopt;
}

}  // namespace pcl_terrain
