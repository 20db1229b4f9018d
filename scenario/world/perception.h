// Simulated perception (thesis 6.2.1, 6.3.1, Appendix A.2): which objects the head camera
// sees — inside its field of view and range, in line of sight by mj_ray (several rays per
// object, so partly occluded objects are still seen), never inside a closed container — and
// what it reports about them, enriched as RoboSherlock's results were (pose with seeded noise,
// dimensions, colour, shape, type, detection ids), with a configurable false-negative rate.
// Parameters: perception.yaml. Units: metres, radians, seconds of simulated time.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "learners/random.h"
#include "scenario/world/world.h"

namespace autoexp::scenario {

/// What to look for, e.g. (an object ((:type "Cup") (:color "blue"))). Empty fields match
/// anything; `type` is an object type ("cup") or its designator label ("Cup").
struct PerceptionQuery {
  std::string type, category, color, shape;

  static PerceptionQuery any() { return {}; }
  static PerceptionQuery of_type(std::string t) { return {std::move(t), "", "", ""}; }
  static PerceptionQuery of_category(std::string c) { return {"", std::move(c), "", ""}; }
  static PerceptionQuery of_color(std::string c) { return {"", "", std::move(c), ""}; }
};

/// Where to look: a knowledge-base location (objects lying on or in it) and/or a world box;
/// both empty means anywhere in view.
struct PerceptionRegion {
  std::string location;
  std::optional<Box> box;  ///< world frame, axis-aligned (centre, half extents)
};

/// One perceived object.
struct PerceivedObject {
  std::string name;  ///< the simulated body (Gazebo-style ground truth id for manipulation)
  std::string type, label, category, shape, color_name;
  Vec3 color_rgb{};
  Pose pose;                    ///< object frame (bottom centre) with noise
  Vec3 dimensions{};            ///< bounding box with noise
  std::string location;         ///< the location it lies on or in (from the perceived pose), or ""
  double visible_fraction = 0;  ///< share of the rays that reached it
  int cluster_id = 0;           ///< index in this result list
  int object_id = 0;            ///< stable index of the object in the scene
  double timestamp = 0;         ///< simulated time of the observation
};

/// The head camera's view of a World. Holds the world by reference (it must outlive this)
/// and its own generator for noise and false negatives.
class Perception {
 public:
  /// Noise and false negatives come from the "perception" stream of `seed`.
  Perception(const World& world, std::uint64_t seed);

  /// The matching objects the camera sees now, in scene order.
  std::vector<PerceivedObject> see(const PerceptionQuery& query,
                                   const PerceptionRegion& region = {});

  /// Share (0..1) of the rays from the camera that reach the object unobstructed, counting
  /// rays to points outside the field of view or range as blocked; 0 inside a closed
  /// container. No noise, no false negatives.
  double visible_fraction(const std::string& object) const;

  /// True when the object is inside a container that is not open (its location).
  bool hidden_in_closed_container(const std::string& object) const;

 private:
  const World* world_;
  Rng rng_;
  int camera_ = -1;
};

/// JSON form of a perceived object (keys sorted).
nlohmann::json to_json(const PerceivedObject& object);

/// The designator form, as in thesis 6.3.1:
/// (an object ((:type "Cup") (:pose ...) (:colors ...) (:shape :cylinder) (:dimensions ...)
///  (:detection ((:clusterid 0) (:objectid 3))) (:timestamp 12.3)))
std::string to_designator(const PerceivedObject& object);

}  // namespace autoexp::scenario
