// The table-setting knowledge base: meal preferences (thesis Table 1.1a), tableware per dish
// (Table 1.1b), seat places (Table 1.2, Figure 1.5), object properties and grasps, the
// kitchen's semantic map (surfaces, containers and how they open), usual residence locations,
// and the parameters of the problem generator, scene initialisation and perception.
// All of it is YAML under scenario/knowledge/; this header is its C++ query API.
// Units: metres, radians, kilograms; poses in the world frame of scenario/models/kitchen.xml.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace autoexp::scenario {

using Vec3 = std::array<double, 3>;
/// A closed interval [lo, hi].
using Interval = std::pair<double, double>;

/// Every problem found while loading the knowledge base, each as
/// "FILE:LINE:COL: what is wrong; expected ...".
class KnowledgeError : public std::runtime_error {
 public:
  explicit KnowledgeError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

/// An axis-aligned box in some frame: centre and half extents.
struct Box {
  Vec3 pos{};
  Vec3 size{};
};

/// One visual primitive of an object (MJCF semantics of type, size and fromto).
struct VisualGeom {
  std::string type;                             ///< box, cylinder, capsule, ellipsoid, sphere
  Vec3 pos{};                                   ///< centre in the object frame
  std::vector<double> size;                     ///< MJCF size
  std::optional<std::array<double, 6>> fromto;  ///< capsule end points, when given
  std::array<double, 4> rgba{0.5, 0.5, 0.5, 1};
};

/// A grasp as a TCP target in the object frame (see objects.yaml).
struct Grasp {
  std::string name;
  Vec3 position{};   ///< TCP position
  Vec3 approach{};   ///< TCP +x: the direction the gripper moves in to grasp (unit)
  Vec3 closing{};    ///< TCP +y: the direction the fingers move in (unit, orthogonal to approach)
  double width = 0;  ///< object width between the fingers
  int symmetry = 1;  ///< rotations about object z by 360/symmetry deg are equivalent; 0 = any
  double pregrasp = 0.1;  ///< distance back along the approach for the pre-grasp pose
};

/// An object type (objects.yaml).
struct ObjectType {
  std::string name;      ///< key, e.g. "butter_knife"
  std::string label;     ///< designator type, e.g. "ButterKnife"
  std::string category;  ///< tableware, cutlery, food, perishable, decoration, misc, obstacle
  std::string shape;     ///< cylinder, flat, round, elongated, box
  std::string color_name;
  Vec3 color_rgb{};
  double mass = 0;      ///< kg
  Vec3 dimensions{};    ///< bounding box
  bool shared = false;  ///< one per table however many persons need it
  bool two_handed = false;
  std::vector<Box> collision;
  std::vector<VisualGeom> visual;
  std::vector<Grasp> grasps;
};

/// True for a thin flat thing lying on a surface (a newspaper): it takes no room there, what
/// is put down on it stands on it. Tableware is never stood upon (a plate is flat, but not
/// for that).
bool can_be_stood_upon(const ObjectType& type);

/// How a container opens (furniture.yaml `containers`).
struct Container {
  enum class Kind { kPrismatic, kRevolute };
  std::string name, label, furniture;
  Kind kind = Kind::kPrismatic;
  std::string joint;  ///< MJCF joint name
  std::string body;   ///< MJCF body that moves (drawer, door)
  Vec3 axis{};        ///< joint axis (world, closed)
  Vec3 anchor{};      ///< a point on the axis (world)
  Interval range{};   ///< joint limits; closed at range.first (m or rad)
  std::string handle_site;
  Vec3 handle_position{}, handle_approach{}, handle_closing{};  ///< world, closed
  double open_degree = 0.6;  ///< normalised opening from which the inside is accessible
  /// A door on cam hinges pulls itself shut with `self_closing_torque` (N m) while it is open
  /// less than this normalised degree (0: it does not): the world applies the torque, and a
  /// robot closing the door may let go there.
  double self_closing_degree = 0;
  double self_closing_torque = 0;

  /// Normalised opening degree (0 closed .. 1 fully open) of joint value `q`.
  double degree(double q) const;
  /// Joint value of normalised opening degree `degree` (clamped to 0..1).
  double joint_value(double degree) const;
};

/// A place where objects can reside (furniture.yaml `locations`).
struct Location {
  std::string name, label, furniture;
  std::string site;       ///< MJCF box site bounding object centres, on the supporting surface
  std::string container;  ///< empty for open surfaces
  std::array<double, 2> extent{};  ///< half extents (x, y) of the site: where centres may go
  double clearance = 0;            ///< largest object height that fits
  bool is_container() const { return !container.empty(); }
};

/// A counter a table can be set on, with its seat sites (index = a person's seat number).
struct Table {
  std::string name;
  std::vector<std::string> locations;
  std::vector<std::string> seats;
};

/// A location with its prior probability of holding some object.
struct ResidenceEntry {
  std::string location;
  double prior = 0;
};

/// A person's meal (Table 1.1a).
struct MealPreference {
  bool eats_out = false;
  std::vector<std::string> dishes;
};

/// A seat region in the seat frame (x away from the person, y to the person's left).
struct SeatRegion {
  std::optional<Interval> x, y;
};

/// The problem generator's rules (sampler.yaml).
struct SamplerRules {
  std::vector<std::string> guests, days, meals;
  double meet_probability_workday = 0.2;
  double meet_probability_weekend = 0.5;
  /// (day type, meal) pairs at which the guests never meet.
  std::vector<std::pair<std::string, std::string>> never_together;
  std::string table = "meal_table";
};

/// Scene initialisation parameters (scene.yaml); see the file for their meaning.
struct SceneConfig {
  double availability_factor = 1.0;
  double unusual_place_probability = 0.15;
  double position_noise = 0.06;
  double distractor_probability = 0.3;
  std::vector<std::string> distractor_types;
  std::pair<int, int> clutter_count{0, 3};
  std::vector<std::string> clutter_types, clutter_locations;
  double clutter_seat_area_probability = 0.4;
  std::pair<int, int> obstacle_count{0, 2};
  std::vector<std::string> obstacle_types;
  std::vector<std::array<double, 4>> obstacle_areas;  ///< [x0, y0, x1, y1]
  double keep_clear_radius = 0.9;
  Interval chair_pull_out{0, 0.35}, chair_lateral{-0.08, 0.08}, chair_yaw{-0.25, 0.25};
  Vec3 robot_start{};        ///< x, y, yaw
  double settle_time = 0.4;  ///< s of simulated time
};

/// Simulated perception parameters (perception.yaml).
struct PerceptionConfig {
  std::string camera = "head_camera";
  Interval range{0.25, 3.5};
  double aspect = 4.0 / 3.0;
  int rays_per_box = 9;
  double min_visible_fraction = 0.2;
  double false_negative_rate = 0.05;
  double position_noise = 0.005;  ///< horizontal
  /// Vertical: an object resting on a support is fitted onto the support's plane, which an
  /// RGB-D camera measures far better than the object's horizontal position.
  double height_noise = 0.001;
  double yaw_noise = 0.03;
  double dimension_noise = 0.03;
};

/// The loaded knowledge base. Immutable after load; cheap queries; every "unknown name" is a
/// std::out_of_range naming what was asked for.
class KnowledgeBase {
 public:
  /// Loads every YAML file of `dir` (persons, meals, seat_places, objects, furniture,
  /// residence, sampler, scene, perception) and cross-checks the names between them.
  /// Throws KnowledgeError with every problem found.
  static KnowledgeBase load(const std::filesystem::path& dir);
  /// The repository's knowledge directory (scenario/knowledge under autoexp::kSourceDir).
  static std::filesystem::path default_dir();

  // --- Table 1.1a: persons and meals ---
  const std::vector<std::string>& persons() const { return person_names_; }
  /// "workday" or "weekend" for a week day ("monday" ... "sunday").
  const std::string& day_type(const std::string& day) const;
  MealPreference preference(const std::string& person, const std::string& day,
                            const std::string& meal) const;
  /// The person's usual seat number (index into Table::seats).
  int seat_number(const std::string& person) const;

  // --- Table 1.1b: tableware per dish ---
  const std::vector<std::string>& tableware(const std::string& dish) const;
  /// Object types one person needs for a meal (each type once, in first-mentioned order);
  /// empty when the person eats out.
  std::vector<std::string> objects_for(const std::string& person, const std::string& day,
                                       const std::string& meal) const;

  // --- Table 1.2 / Figure 1.5: places at a seat ---
  /// Seat regions of an object type, e.g. {"right", "behind"} for "cup"; empty when the type
  /// can go anywhere free on the table.
  std::vector<std::string> seat_places(const std::string& type) const;
  /// True when the type has no designated place ("unmentioned objects can go anywhere free").
  bool goes_anywhere(const std::string& type) const;
  /// Where the centre of an object with these regions goes, in the seat frame:
  /// {x interval, y interval}. Throws std::out_of_range for unknown regions and
  /// std::invalid_argument when the regions do not intersect.
  std::pair<Interval, Interval> seat_region_box(const std::vector<std::string>& regions) const;
  /// The seat area in the seat frame ({x, y} intervals).
  std::pair<Interval, Interval> seat_area() const { return seat_area_; }
  const std::map<std::string, SeatRegion>& seat_regions() const { return regions_; }

  // --- objects ---
  const ObjectType& object_type(const std::string& name) const;
  bool has_object_type(const std::string& name) const;
  /// All type names in file order.
  const std::vector<std::string>& object_types() const { return type_names_; }
  /// The type whose designator label is `label` ("ButterKnife" -> butter_knife).
  const ObjectType& object_type_by_label(const std::string& label) const;
  const std::vector<Grasp>& grasps(const std::string& type) const;

  // --- semantic map ---
  const Location& location(const std::string& name) const;
  bool has_location(const std::string& name) const;
  const std::vector<std::string>& locations() const { return location_names_; }
  const Container& container(const std::string& name) const;
  const std::vector<std::string>& containers() const { return container_names_; }
  /// The container a location is inside, or nullptr for open surfaces.
  const Container* container_of(const std::string& location) const;
  const Table& table(const std::string& name) const;
  const std::vector<std::string>& tables() const { return table_names_; }
  /// True when an object of `type` fits the location (height clearance and footprint).
  bool fits(const std::string& type, const std::string& location) const;

  // --- residence (thesis 4.3.5 possible-residence-locations) ---
  /// The usual locations of an object type in priority order (its own entry, else its
  /// category's).
  std::vector<ResidenceEntry> usual_locations(const std::string& type) const;
  /// The usual locations, then every other location the object fits in (furniture.yaml order)
  /// with the unusual prior: where a search plan should look, in order.
  std::vector<ResidenceEntry> possible_residence_locations(const std::string& type) const;
  /// True when `location` is one of the type's usual locations.
  bool is_usual_location(const std::string& type, const std::string& location) const;
  /// Where the simulated household really keeps objects of `type` (household.yaml, by type,
  /// else by category; else the robot's usual locations): the world's scene sampler draws
  /// from this, the robot's plans never read it — experience must find the difference.
  std::vector<ResidenceEntry> household_locations(const std::string& type) const;

  // --- configuration of the generators ---
  const SamplerRules& sampler_rules() const { return sampler_; }
  const SceneConfig& scene_config() const { return scene_; }
  const PerceptionConfig& perception_config() const { return perception_; }
  double unusual_prior() const { return unusual_prior_; }

 private:
  friend struct KnowledgeLoader;

  struct Person {
    int seat = 0;
    // day type -> meal -> preference
    std::map<std::string, std::map<std::string, MealPreference>> meals;
  };

  std::map<std::string, std::string> day_types_;  // day -> day type
  std::vector<std::string> meal_names_;
  std::vector<std::string> person_names_;
  std::map<std::string, Person> persons_;
  std::map<std::string, std::vector<std::string>> dishes_;
  std::pair<Interval, Interval> seat_area_{};
  std::pair<Interval, Interval> neutral_{};
  std::map<std::string, SeatRegion> regions_;
  std::map<std::string, std::vector<std::string>> places_;
  std::vector<std::string> anywhere_;
  std::vector<std::string> type_names_;
  std::map<std::string, ObjectType> types_;
  std::vector<std::string> location_names_;
  std::map<std::string, Location> locations_;
  std::vector<std::string> container_names_;
  std::map<std::string, Container> containers_;
  std::vector<std::string> table_names_;
  std::map<std::string, Table> tables_;
  std::map<std::string, std::vector<ResidenceEntry>> residence_by_type_;
  std::map<std::string, std::vector<ResidenceEntry>> residence_by_category_;
  std::map<std::string, std::vector<ResidenceEntry>> household_by_type_;
  std::map<std::string, std::vector<ResidenceEntry>> household_by_category_;
  double unusual_prior_ = 0.01;
  SamplerRules sampler_;
  SceneConfig scene_;
  PerceptionConfig perception_;
};

}  // namespace autoexp::scenario
