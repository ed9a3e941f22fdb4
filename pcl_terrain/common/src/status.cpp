#include "pcl_terrain/common/status.h"

namespace pcl_terrain {

const char* toString(Status status) {
  switch (status) {
    case Status::Ok: return "ok";
    case Status::InsufficientData: return "insufficient_data";
    case Status::Error: return "error";
  }
  return "error";
}

std::optional<Status> statusFromString(const std::string& name) {
  for (Status s : {Status::Ok, Status::InsufficientData, Status::Error})
    if (name == toString(s)) return s;
  return std::nullopt;
}

}  // namespace pcl_terrain
