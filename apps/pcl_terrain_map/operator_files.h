#pragma once
// The per-frame side files of pcl_terrain_map, JSON Lines with one object per frame:
//   --attitude: {"file": "f03.pcd", "roll_deg": 1.5, "pitch_deg": -4.0}  (the robot's
//   heading-attitude sensor)
//   --train:    {"file": "f03.pcd", "action": "go left", "conditions": ["obstacle_front",
//   "pitch_deg > 10"]}
//   --odometry: {"file": "f03.pcd", "dx": 0.1, "dy": 0.0, "dyaw_deg": 1.0}  (motion since the
//   previous frame)
// "file" matches a frame by its path as listed or by its file name. Blank lines and lines starting
// with '#' are skipped.
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// The robot's attitude for one frame [deg].
struct FrameAttitude {
  double roll_deg = 0.0;   // positive: left side up
  double pitch_deg = 0.0;  // positive: nose down (the sensor pitch convention)
  int line = 0;            // line in the attitude file (1-based), for messages
};

/// The robot's own estimate of its motion since the previous frame, in the previous robot frame.
struct FrameOdometry {
  double dx = 0.0;        // [m] forward
  double dy = 0.0;        // [m] left
  double dyaw_deg = 0.0;  // [deg] counter-clockwise
  int line = 0;           // line in the odometry file (1-based), for messages
};

/// What the operator says the robot should have done for one frame.
struct OperatorAction {
  std::string file;    // frame, as written in the file
  std::string action;  // the correct action
  std::vector<std::string>
      conditions;  // the new rule's conditions (text); empty: the tool picks one
  int line = 0;    // line in the train file (1-based), for messages
};

/// Side-file entries keyed by the "file" value. Throws std::runtime_error "FILE:LINE: reason" for
/// an unreadable file, a line that is not a JSON object, a missing or mistyped key, an unknown
/// key, a non-finite or absurd (|angle| >= 90 deg) value, or a frame listed twice.
std::map<std::string, FrameAttitude> readAttitudeFile(const std::string& path);
/// As readAttitudeFile(), for the train file (action non-empty; conditions an array of strings).
std::map<std::string, OperatorAction> readTrainFile(const std::string& path);
/// As readAttitudeFile(), for the odometry file (dx, dy within +-100 m, |dyaw_deg| < 180; missing
/// keys 0).
std::map<std::string, FrameOdometry> readOdometryFile(const std::string& path);

/// The key of a frame's entry: its path as listed, else its file name; nullopt if neither is there.
template <typename T>
std::optional<std::string> keyFor(const std::map<std::string, T>& entries,
                                  const std::string& frame);

/// A side file's entries (T has a `line`), and which of them the frames of the sequence took.
template <typename T>
class SideEntries {
 public:
  SideEntries() = default;
  /// `path`: the side file, for messages.
  SideEntries(std::string path, std::map<std::string, T> entries)
      : path_(std::move(path)), entries_(std::move(entries)) {}

  /// The entry of `frame` (see keyFor), marked as taken; nullopt if there is none.
  std::optional<T> take(const std::string& frame) {
    const std::optional<std::string> key = keyFor(entries_, frame);
    if (!key) return std::nullopt;
    taken_.insert(*key);
    return entries_.at(*key);
  }

  /// Prints "tool: FILE:LINE: frame 'X' is not in the sequence" on stderr for every entry no frame
  /// took (a typo or a wrong folder); true if there was one.
  bool reportUntaken(const std::string& tool) const {
    bool any = false;
    for (const auto& [name, entry] : entries_)
      if (!taken_.count(name)) {
        std::cerr << tool << ": " << path_ << ":" << entry.line << ": frame '" << name
                  << "' is not in the sequence\n";
        any = true;
      }
    return any;
  }

 private:
  std::string path_;
  std::map<std::string, T> entries_;
  std::set<std::string> taken_;
};

}  // namespace pcl_terrain::apps
