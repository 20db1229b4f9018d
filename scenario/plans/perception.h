// Simulated perception for the plans (thesis 6.2.1, 6.3.1): what the robot's head camera sees
// in the MuJoCo world now — objects in range and field of view with a line of sight (rays to
// sample points of their collision boxes), each missed with the false-negative rate and
// reported with Gaussian pose noise, all drawn from the episode's seeded perception stream.
// Parameters: scenario/knowledge/perception.yaml. (The world's own perception module is to
// replace this one; the plans only depend on the interface below.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learners/random.h"
#include "scenario/world/world.h"

namespace autoexp::scenario::plans {

/// One detection.
struct PerceivedObject {
  std::string name;             ///< the object's identity in the simulation (body name)
  std::string type;             ///< object type (knowledge base)
  Vec3 position{};              ///< perceived position of the object frame (world, m)
  double yaw = 0;               ///< perceived yaw (rad)
  double visible_fraction = 0;  ///< share of sample rays that reached the object
  double distance = 0;          ///< from the camera (m)
};

/// The camera model.
class Perception {
 public:
  /// `world` must outlive this; `seed` is the episode's perception stream.
  Perception(const World& world, std::uint64_t seed);
  /// Objects the head camera sees now, by name.
  std::vector<PerceivedObject> perceive();
  /// Number of perceive() calls so far.
  int queries() const { return queries_; }

 private:
  const World* world_;
  Rng rng_;
  int camera_ = -1;
  int queries_ = 0;
};

}  // namespace autoexp::scenario::plans
