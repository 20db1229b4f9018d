// A deterministic table-setting-like test worker for the report, ask, replay and export
// tests: from AUTOEXP_SEED and AUTOEXP_VARIANCE it derives a small kitchen episode (objects
// per attendant and meal, hidden residence locations, searches in knowledge-base order,
// grasps from Gaussian base poses, retries, failures thrown, caught and rethrown, base
// travel paths) and records it through the recorder into $AUTOEXP_EPISODE_DIR/episode.db.
// There is no physics: success depends on the sampled parameters by fixed rules, so the
// archive has structure to find (where to stand, which objects are hard, where things are).
// AUTOEXP_TEST_PERTURB=1 changes one RTP, to give replay tests a real divergence. When
// AUTOEXP_FRAMES_DIR is set (`autoexp replay --frames`), every base movement ends with a
// top-down free-camera PNG frame there (places, the base's trail, the base and its heading);
// the frames never change what is recorded.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <png.h>

#include <nlohmann/json.hpp>

#include "learners/random.h"
#include "recorder/recorder.h"

namespace {

using autoexp::Rng;
using autoexp::recorder::ContextScope;
using autoexp::recorder::Pose;
using autoexp::recorder::Recorder;

struct Place {
  const char* name;
  double x, y;  // metres, map frame
};
// Knowledge-base search order of residence locations, and the meal table.
const Place kLocations[] = {{"counter", 1.0, 3.0},
                            {"drawer", 1.8, 3.2},
                            {"cupboard", 0.4, 2.2},
                            {"fridge", 3.2, 3.4},
                            {"dishwasher", 2.4, 3.1}};
const Place kTable = {"table", 2.6, 0.6};

// Where each object type really is: a probability per location (kLocations order).
struct ObjectKind {
  const char* type;
  double residence[5];
  double difficulty;  // added failure probability of a grasp
};
const ObjectKind kObjects[] = {{"Plate", {0.2, 0.0, 0.7, 0.0, 0.1}, 0.05},
                               {"Cup", {0.3, 0.0, 0.4, 0.0, 0.3}, 0.0},
                               {"Knife", {0.1, 0.8, 0.0, 0.0, 0.1}, 0.25},
                               {"Fork", {0.1, 0.8, 0.0, 0.0, 0.1}, 0.2},
                               {"Milk", {0.0, 0.0, 0.0, 1.0, 0.0}, 0.1}};

const ObjectKind& kind(const std::string& type) {
  for (const auto& k : kObjects)
    if (type == k.type) return k;
  return kObjects[0];
}

std::vector<std::string> meal_objects(const std::string& meal) {
  if (meal == "breakfast") return {"Plate", "Cup", "Knife", "Milk"};
  if (meal == "lunch") return {"Plate", "Fork"};
  return {"Plate", "Fork", "Knife", "Cup"};
}

Pose yaw_pose(const std::string& frame, double x, double y, double yaw) {
  return Pose{frame, x, y, 0, 0, 0, std::sin(yaw / 2), std::cos(yaw / 2)};
}

// Top-down frames of the kitchen (180 x 180 px, 40 px/m, map x right, y up from (-0.5, -0.5)
// m) written to AUTOEXP_FRAMES_DIR as frame-00001.png, frame-00002.png, ...
class FrameWriter {
 public:
  explicit FrameWriter(const char* dir) : dir_(dir ? dir : "") {}
  bool enabled() const { return !dir_.empty(); }
  void trail(double x, double y) {
    if (enabled()) trail_.push_back({x, y});
  }
  void write(double x, double y, double yaw) {
    if (!enabled()) return;
    std::vector<unsigned char> rgb(kSize * kSize * 3, 245);
    auto dot = [&](double mx, double my, int radius, unsigned char r, unsigned char g,
                   unsigned char b) {
      const int cx = static_cast<int>((mx + 0.5) * 40),
                cy = kSize - static_cast<int>((my + 0.5) * 40);
      for (int py = cy - radius; py <= cy + radius; ++py)
        for (int px = cx - radius; px <= cx + radius; ++px) {
          if (px < 0 || py < 0 || px >= kSize || py >= kSize) continue;
          unsigned char* p = &rgb[static_cast<std::size_t>((py * kSize + px) * 3)];
          p[0] = r, p[1] = g, p[2] = b;
        }
    };
    for (const auto& place : kLocations) dot(place.x, place.y, 6, 170, 170, 170);
    dot(kTable.x, kTable.y, 10, 190, 150, 110);
    for (const auto& [tx, ty] : trail_) dot(tx, ty, 0, 40, 70, 160);
    for (int i = 1; i <= 6; ++i)
      dot(x + 0.04 * i * std::cos(yaw), y + 0.04 * i * std::sin(yaw), 1, 20, 20, 20);
    dot(x, y, 4, 210, 40, 40);
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = image.height = kSize;
    image.format = PNG_FORMAT_RGB;
    char name[32];
    std::snprintf(name, sizeof name, "/frame-%05d.png", ++count_);
    if (!png_image_write_to_file(&image, (dir_ + name).c_str(), 0, rgb.data(), 0, nullptr))
      std::fprintf(stderr, "worker: cannot write frame %s: %s\n", name, image.message);
  }

 private:
  static constexpr int kSize = 180;
  std::string dir_;
  std::vector<std::pair<double, double>> trail_;
  int count_ = 0;
};

class Episode {
 public:
  Episode(Recorder& recorder, double& clock, Rng& rng) : rec_(recorder), t_(clock), rng_(rng) {}

  // Drives the base in a straight line to (x, y), recording its path; returns the failure
  // thrown (id 0: none).
  autoexp::recorder::FailureId navigate(ContextScope& parent, double x, double y, bool may_fail) {
    auto nav = parent.child("navigate", "BaseMovement");
    nav.rtp("goal", Pose{"map", x, y, 0, 0, 0, 0, 1});
    const double dx = x - bx_, dy = y - by_;
    const double dist = std::hypot(dx, dy);
    const double yaw = std::atan2(dy, dx);
    const int steps = std::max(1, static_cast<int>(dist / 0.05));
    for (int i = 1; i <= steps; ++i) {
      t_ += dist / steps / 0.5;
      rec_.record_transform("base_footprint",
                            yaw_pose("map", bx_ + dx * i / steps, by_ + dy * i / steps, yaw));
      frames_.trail(bx_ + dx * i / steps, by_ + dy * i / steps);
    }
    frames_.write(x, y, yaw);
    bx_ = x;
    by_ = y;
    if (may_fail && rng_.bernoulli(0.06))
      return nav.fail("LocationNotReached", "base goal blocked");
    return {};
  }

  // Searches `type` at every location in knowledge-base order; returns the index or -1.
  int search(ContextScope& parent, const std::string& type, int truth) {
    auto search = parent.child("search-object");
    search.rtp("object_type", type);
    for (int i = 0; i < 5; ++i) {
      const auto& loc = kLocations[i];
      auto at = search.child("search-at-location");
      at.rtp("location", loc.name);
      navigate(at, loc.x - 0.6, loc.y - 0.6, false);
      auto perceive = at.child("perceive");
      t_ += 0.4 + 0.3 * rng_.uniform01();
      if (i != truth) {
        const auto failure = perceive.fail("ObjectNotFound", type + " not at " + loc.name);
        at.catch_failure(failure);
        at.rethrow_failure(failure);
        at.end(false, "ObjectNotFound");
        search.catch_failure(failure);
        continue;
      }
      perceive.add_object(lower(type) + "_1", type, "perceptionResult",
                          {{"location", loc.name}, {"x", loc.x}, {"y", loc.y}});
      perceive.succeed();
      at.succeed();
      search.result("location", loc.name);
      search.succeed();
      return i;
    }
    search.fail("ObjectNotFound", type + " found nowhere");
    return -1;
  }

  // Grasps from sampled base poses (up to three tries).
  bool fetch(ContextScope& parent, const std::string& type, int location,
             const std::vector<std::string>& arms) {
    auto fetch = parent.child("fetch-object");
    fetch.rtp("object_type", type);
    fetch.rtp("location", kLocations[location].name);
    for (int attempt = 0; attempt < 3; ++attempt) {
      const double dist = rng_.normal(0.62, 0.16);
      const double angle = rng_.normal(0.0, 0.7);  // robot position around the object, rad
      const double heading = rng_.normal(0.0, 0.3);
      const std::string arm = arms[rng_.uniform_int(0, static_cast<int>(arms.size()) - 1)];
      const auto& loc = kLocations[location];
      const double rx = -dist * std::cos(angle), ry = -dist * std::sin(angle);
      if (const auto failure = navigate(fetch, loc.x + rx, loc.y + ry, true); failure.value) {
        failures_.push_back(failure);
        fetch.catch_failure(failure);
        continue;
      }
      auto pick = fetch.child("pick-up", "PickingUpAnObject");
      pick.rtp("arm", arm);
      pick.rtp("distance", dist);
      pick.rtp("angle", angle);
      pick.rtp("base_pose_relative", yaw_pose("object", rx, ry, angle + heading));
      pick.add_object(lower(type) + "_1", type, "objectActedOn");
      // Reachable within 0.45..0.8 m, facing it, from the side of the arm.
      double p_fail = kind(type).difficulty + 0.08;
      if (dist < 0.45 || dist > 0.8) p_fail += 0.6;
      if (std::abs(heading) > 0.4) p_fail += 0.25;
      if ((arm == "left") == (angle > 0.3)) p_fail += 0.15;
      if (location == 1 || location == 3) p_fail += 0.1;  // drawer and fridge are cramped
      t_ += 2.0 + 2.0 * rng_.uniform01();
      if (rng_.bernoulli(std::min(p_fail, 0.95))) {
        failures_.push_back(pick.fail("ManipulationPoseUnreachable",
                                      "no IK for <" + arm + "> arm & \"tilted\" grasp"));
        fetch.catch_failure(failures_.back());
        continue;
      }
      pick.succeed();
      fetch.rtp("arm", arm);
      fetch.succeed();
      return true;
    }
    if (!failures_.empty()) fetch.rethrow_failure(failures_.back());
    fetch.end(false, "ManipulationPoseUnreachable");
    return false;
  }

  bool place(ContextScope& parent, const std::string& type, const std::string& seat) {
    auto place = parent.child("place-object");
    place.rtp("object_type", type);
    place.rtp("seat", seat);
    navigate(place, kTable.x, kTable.y - 0.5, false);
    for (int attempt = 0; attempt < 2; ++attempt) {
      auto down = place.child("put-down");
      const double offset = rng_.uniform(-0.25, 0.25);
      down.rtp("offset", offset);
      t_ += 1.5 + rng_.uniform01();
      if (std::abs(offset) > 0.18) {
        failures_.push_back(down.fail("ManipulationPoseUnreachable", "placement out of reach"));
        place.catch_failure(failures_.back());
        continue;
      }
      down.succeed();
      place.succeed();
      return true;
    }
    place.rethrow_failure(failures_.back());
    place.end(false, "ManipulationPoseUnreachable");
    return false;
  }

  static std::string lower(std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }

 private:
  Recorder& rec_;
  double& t_;
  Rng& rng_;
  double bx_ = 0, by_ = 0;
  std::vector<autoexp::recorder::FailureId> failures_;
  FrameWriter frames_{std::getenv("AUTOEXP_FRAMES_DIR")};
};

}  // namespace

int main() {
  const char* dir = std::getenv("AUTOEXP_EPISODE_DIR");
  const char* seed_text = std::getenv("AUTOEXP_SEED");
  if (!dir || !seed_text) return 2;
  const std::uint64_t seed = std::strtoull(seed_text, nullptr, 10);
  const char* variance_text = std::getenv("AUTOEXP_VARIANCE");
  const auto variance = nlohmann::json::parse(variance_text ? variance_text : "{}");
  const bool perturb = std::getenv("AUTOEXP_TEST_PERTURB") != nullptr;

  std::vector<std::string> attendants = {"tim"}, arms = {"left", "right"};
  if (variance.contains("attendants")) attendants = variance["attendants"].get<decltype(arms)>();
  if (variance.contains("allowed-arms")) arms = variance["allowed-arms"].get<decltype(arms)>();
  const std::string meal = variance.value("mealtime", "breakfast");
  const std::string day = variance.value("dayoftheweek", "monday");

  double sim_time = 0;
  autoexp::recorder::RecorderOptions options;
  options.episode_db = std::string(dir) + "/episode.db";
  options.clock = [&] { return sim_time; };
  options.metadata = {{"seed", seed_text}, {"variance", variance.dump()}};
  Recorder recorder(options);
  Rng rng(autoexp::stream_seed(seed, "world"));
  Episode episode(recorder, sim_time, rng);
  int placed = 0, required = 0;
  {
    auto root = recorder.begin_context("set-table");
    root.rtp("mealtime", meal);
    root.rtp("dayoftheweek", day);
    root.rtp("attendants", static_cast<double>(attendants.size()));
    for (const auto& person : attendants) {
      for (const auto& type : meal_objects(meal)) {
        ++required;
        // Where the object really is, from its residence distribution.
        const double u = rng.uniform01();
        int truth = 0;
        for (double acc = 0; truth < 5; ++truth) {
          acc += kind(type).residence[truth];
          if (u < acc) break;
        }
        auto task = root.child("fetch-and-place");
        task.rtp("object_type", type);
        task.rtp("seat", person);
        if (perturb && required == 1) task.rtp("perturbed", true);
        const int found = episode.search(task, type, truth);
        if (found < 0) {
          task.end(false, "ObjectNotFound");
          continue;
        }
        if (!episode.fetch(task, type, found, arms) || !episode.place(task, type, person)) {
          task.end(false, "ManipulationPoseUnreachable");
          continue;
        }
        task.succeed();
        ++placed;
      }
    }
    if (placed == required) {
      root.succeed();
    } else {
      root.fail("TableNotSet", std::to_string(required - placed) + " objects not placed");
    }
  }
  recorder.set_outcome(placed == required ? "success"
                                          : "failed: " + std::to_string(placed) + " of " +
                                                std::to_string(required) + " placed");
  recorder.finish();
  std::printf("worker: done\n");
  return 0;
}
