// The thesis's tf throttling: a frame's pose is kept only when it moved more than a
// threshold since its last kept sample, or when a keep-alive period of simulated time passed.
#pragma once

#include <map>
#include <string>

#include "recorder/recorder_options.h"
#include "recorder/value.h"

namespace autoexp::recorder::internal {

class TfThrottle {
 public:
  explicit TfThrottle(const TransformThrottle& settings) : settings_(settings) {}

  /// True when the sample of `child_frame` (pose in pose.frame) at simulated time `t` (s)
  /// is to be stored; remembers it as the frame's last stored sample then. The first sample
  /// of a frame, a change of parent frame, a move beyond the thresholds and a sample at
  /// least keepalive_s after the last stored one are stored.
  bool keep(const std::string& child_frame, const Pose& pose, double t);

  /// Forgets every frame (new episode).
  void clear() { last_.clear(); }

 private:
  struct Sample {
    Pose pose;
    double time;
  };
  TransformThrottle settings_;
  std::map<std::string, Sample> last_;
};

/// Angle (radians, in [0, pi]) of the rotation between two unit quaternions.
double rotation_angle(const Pose& a, const Pose& b);

}  // namespace autoexp::recorder::internal
