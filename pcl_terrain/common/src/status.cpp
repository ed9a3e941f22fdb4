#include "pcl_terrain/common/status.h"

#include "pcl_terrain/common/enum_names.h"

namespace pcl_terrain {
namespace {
constexpr EnumName<Status> kNames[] = {
    {Status::Ok, "ok"}, {Status::InsufficientData, "insufficient_data"}, {Status::Error, "error"}};
}  // namespace

const char* toString(Status status) {
  return enumName(kNames, status, "error");
}

std::optional<Status> statusFromString(const std::string& name) {
  return enumFromName(kNames, name);
}

}  // namespace pcl_terrain
