// Test archives for the experience learners, written through the real recorder into real
// SQLite files: the thesis's fetch example (Algorithm 5.1 / Table 5.2: Search, Approach,
// Grasp under a Fetch, failing by Algorithm 5.4's rules) and a small table-setting world
// whose objects live in some places more than others and whose grasps succeed only from
// some base poses — the structure the tablesetter's plans record.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>

#include "learners/random.h"
#include "recorder/recorder.h"

namespace autoexp::learners::test {

/// A fresh directory under the temp dir, removed on destruction.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ =
        std::filesystem::temp_directory_path() /
        ("autoexp-experience-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// `episodes` fetches: x, y uniform in [0, 10) annotated on Fetch; Search fails with
/// ObjectNotFound when x > 7 or y > 7; Approach fails with LocationNotReached when x > 7 or
/// y > 5; Grasp (obj-dist uniform in [0, 5)) fails with ManipulationFailure when
/// obj-dist > 3. A failed child ends the Fetch with the same failure.
inline void write_fetch_archive(const std::filesystem::path& file, int episodes,
                                std::uint64_t seed) {
  Rng rng(seed);
  double now = 0;
  recorder::RecorderOptions o;
  o.episode_db = file;
  o.source_key = "fetch-0";
  o.clock = [&now] { return now; };
  recorder::Recorder r(o);
  for (int e = 0; e < episodes; ++e) {
    if (e > 0) r.start_new_episode("fetch-" + std::to_string(e));
    const double x = rng.uniform(0, 10), y = rng.uniform(0, 10), d = rng.uniform(0, 5);
    auto fetch = r.begin_context("Fetch");
    fetch.rtp("x", x).rtp("y", y);
    std::string failed;
    auto step = [&](const char* task, bool fails, const char* failure, bool with_dist) {
      auto c = fetch.child(task);
      if (with_dist) c.rtp("obj-dist", d);
      now += 1 + rng.uniform01();
      if (!fails) {
        c.succeed();
        return true;
      }
      fetch.rethrow_failure(c.fail(failure));
      failed = failure;
      return false;
    };
    const bool ok = step("Search", x > 7 || y > 7, "ObjectNotFound", false) &&
                    step("Approach", x > 7 || y > 5, "LocationNotReached", false) &&
                    step("Grasp", d > 3, "ManipulationFailure", true);
    now += 0.5;
    fetch.end(ok, failed);
  }
  r.finish();
}

/// `episodes` table-setting episodes, each fetching a cup and a plate. Locations are searched
/// in the order drawer, cupboard, counter; cups are in the cupboard with probability 0.8
/// (else the counter), plates in the drawer with 0.7 (else the cupboard). Each grasp stands
/// at a random distance in [0.4, 0.9) m and direction within ±1.2 rad of the place's
/// preferred one (cupboard: 0, drawer: π/2, counter: −π/2); it succeeds when the distance is
/// within [0.5, 0.8] and the direction within 0.8 rad of the preferred one — and, for plates, only
/// with a side grasp (arm and grasp type are drawn at random, annotated as RTPs "arm" and
/// "grasp-type"). A failed grasp is caught by a WithFailureHandling context and retried from a new
/// pose ("next-base-pose"), at most 3 times. The grasps record their own distance as 0 (the
/// costmaps read the fetch's) unless `grasp_records_distance`. With `places`, every fetched object
/// is then put down (PlacingAnObject) at a spot drawn in [-0.2, 0.2]²: it stays there only
/// where placement-x < 0. With `crowded_far`, most grasps stand far instead (85 %: 0.74–0.80 m,
/// where only 3 in 10 succeed) and the rest near (0.50–0.56 m, where all succeed): the
/// successful grasps are densest where grasps mostly fail (as in the kitchen).
inline void write_tablesetting_archive(const std::filesystem::path& file, int episodes,
                                       std::uint64_t seed, bool grasp_records_distance = false,
                                       bool places = false, bool crowded_far = false) {
  const double kPi = 3.14159265358979323846;
  Rng rng(seed);
  double now = 0;
  recorder::RecorderOptions o;
  o.episode_db = file;
  o.source_key = "ts-0";
  o.clock = [&now] { return now; };
  recorder::Recorder r(o);
  const char* locations[] = {"drawer", "cupboard", "counter"};
  auto preferred = [&](const std::string& l) {
    return l == "cupboard" ? 0.0 : l == "drawer" ? kPi / 2 : -kPi / 2;
  };
  for (int e = 0; e < episodes; ++e) {
    if (e > 0) r.start_new_episode("ts-" + std::to_string(e));
    auto top = r.begin_context("SettingATable");
    top.rtp("meal", e % 2 ? "breakfast" : "lunch");
    bool all = true;
    for (const std::string type : {"cup", "plate"}) {
      const std::string at = type == "cup" ? (rng.bernoulli(0.8) ? "cupboard" : "counter")
                                           : (rng.bernoulli(0.7) ? "drawer" : "cupboard");
      auto fetch = top.child("FetchingAnObject");
      fetch.rtp("object-type", type);
      auto find = fetch.child("FindingObjects");
      find.rtp("object-type", type);
      for (const char* l : locations) {
        auto look = find.child("InspectingLocation");
        look.rtp("object-type", type).rtp("location", l);
        now += 2;
        if (at == l) {
          look.succeed();
          break;
        }
        look.fail("ObjectNotFound");
      }
      find.succeed();
      fetch.rtp("location", at);
      auto handling = fetch.child("WithFailureHandling");
      bool grasped = false;
      for (int attempt = 0; attempt < 3 && !grasped; ++attempt) {
        const bool far = crowded_far && rng.bernoulli(0.85);
        const double distance = !crowded_far ? rng.uniform(0.4, 0.9)
                                : far        ? rng.uniform(0.74, 0.80)
                                             : rng.uniform(0.50, 0.56);
        double angle = preferred(at) + rng.uniform(-1.2, 1.2);
        if (angle > kPi) angle -= 2 * kPi;
        if (angle <= -kPi) angle += 2 * kPi;
        fetch.rtp("robot-object-distance", distance)
            .rtp("robot-object-angle", angle)
            .rtp("base-yaw-offset", rng.uniform(-0.2, 0.2));
        const std::string arm = rng.bernoulli(0.5) ? "left" : "right";
        const std::string grasp = rng.bernoulli(0.5) ? "top" : "side";
        auto pick = handling.child("PickingUpAnObject");
        pick.rtp("object-type", type)
            .rtp("location", at)
            .rtp("robot-object-distance", grasp_records_distance ? distance : 0.0);
        pick.rtp("arm", arm).rtp("grasp-type", grasp);
        now += 3;
        double diff = std::fabs(angle - preferred(at));
        if (diff > kPi) diff = 2 * kPi - diff;
        grasped = distance >= 0.5 && distance <= 0.8 && diff < 0.8 &&
                  !(type == "plate" && grasp == "top") && (!far || rng.bernoulli(0.3));
        if (grasped) {
          pick.succeed();
        } else {
          const auto f = pick.fail("ManipulationPoseUnreachable");
          handling.catch_failure(f);
          if (attempt < 2)
            handling.annotate(recorder::ParameterKind::kAnnotation, "strategy", "next-base-pose");
        }
      }
      if (grasped) {
        handling.succeed();
        fetch.succeed();
        if (places) {
          const double x = rng.uniform(-0.2, 0.2), y = rng.uniform(-0.2, 0.2);
          auto place = top.child("PlacingAnObject");
          place.rtp("object-type", type).rtp("placement-x", x).rtp("placement-y", y);
          place.rtp("placement-yaw", 0.0);
          now += 2;
          if (x < 0) {
            place.succeed();
          } else {
            place.fail("ManipulationFailed");
            all = false;
          }
        }
      } else {
        handling.end(false, "ManipulationPoseUnreachable");
        fetch.end(false, "ManipulationPoseUnreachable");
        all = false;
      }
    }
    now += 1;
    top.end(all, all ? "" : "ManipulationPoseUnreachable");
  }
  r.finish();
}

}  // namespace autoexp::learners::test
