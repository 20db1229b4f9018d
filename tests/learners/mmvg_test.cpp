// K-means, silhouettes, MMVG (thesis 5.6) and costmaps: the original tool's choice on the
// thesis's grasp clusters in compatibility mode, correct silhouettes, densities, nominal
// dimensions as exact indices, angles as angles, seeded sampling, the grasp success costmap.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "learners/costmap.h"
#include "learners/csv.h"
#include "learners/kmeans.h"
#include "learners/mmvg.h"
#include "test_data.h"

using namespace autoexp::learners;
using autoexp::learners::testing::testdata;

namespace {

std::vector<std::vector<double>> grasp_clusters(bool with_z) {
  const CsvTable t = read_csv_file((testdata() / "thesis" / "grasp_clusters.csv").string());
  std::vector<std::vector<double>> rows;
  const std::vector<std::string> names =
      with_z ? std::vector<std::string>{"REL-X", "REL-Y", "REL-Z", "REL-THETA"}
             : std::vector<std::string>{"REL-X", "REL-Y", "REL-THETA"};
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    std::vector<double> row;
    for (const auto& n : names) row.push_back(csv_number(t, r, t.column(n), "grasp_clusters.csv"));
    rows.push_back(row);
  }
  return rows;
}

std::vector<MmvgDimension> pose_dimensions() {
  return {MmvgDimension::linear("x"), MmvgDimension::linear("y"),
          MmvgDimension::angle("theta", true)};
}

// grasp_positions.json: one ["True"|"False", x, y, z] array per line.
std::vector<std::pair<bool, std::vector<double>>> grasp_positions() {
  std::ifstream in(testdata() / "thesis" / "grasp_positions.json");
  std::vector<std::pair<bool, std::vector<double>>> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    out.emplace_back(j[0].get<std::string>() == "True",
                     std::vector<double>{j[1].get<double>(), j[2].get<double>()});
  }
  return out;
}

}  // namespace

TEST_CASE("compatibility mode reproduces the original tool's k = 2 with 8 and 32 points",
          "[mmvg][thesis]") {
  MmvgOptions o;
  o.original_tool = true;
  o.kmax = 5;  // the original searched k = 1..5
  const Mmvg model = Mmvg::fit(grasp_clusters(false), pose_dimensions(), o);
  REQUIRE(model.mixtures().size() == 1);
  const MmvgMixture& m = model.mixtures()[0];
  CHECK(m.k == 2);
  REQUIRE(m.gaussians.size() == 2);
  std::vector<int> sizes = {m.gaussians[0].size, m.gaussians[1].size};
  std::sort(sizes.begin(), sizes.end());
  CHECK(sizes == std::vector<int>{8, 32});
  // The original's printed silhouettes for k = 2..5.
  REQUIRE(m.silhouettes.size() == 5);
  CHECK(m.silhouettes[1] == Approx(0.700).margin(5e-4));
  CHECK(m.silhouettes[2] == Approx(0.596).margin(5e-4));
  CHECK(m.silhouettes[3] == Approx(0.665).margin(5e-4));
  CHECK(m.silhouettes[4] == Approx(0.645).margin(5e-4));
  CHECK(m.gaussians[0].weight == Approx(0.5));
}

TEST_CASE("default mode: correct silhouettes, angles as angles, deterministic", "[mmvg][thesis]") {
  MmvgOptions o;
  o.kmax = 10;
  const Mmvg a = Mmvg::fit(grasp_clusters(false), pose_dimensions(), o);
  const Mmvg b = Mmvg::fit(grasp_clusters(false), pose_dimensions(), o);
  CHECK(a.to_json() == b.to_json());
  const MmvgMixture& m = a.mixtures()[0];
  CHECK(m.k >= 2);
  CHECK(m.silhouettes[0] == 0.0);  // k = 1 has no silhouette
  CHECK(m.silhouettes[static_cast<std::size_t>(m.k - 1)] ==
        *std::max_element(m.silhouettes.begin(), m.silhouettes.end()));
  CHECK(a.feature_count() == 4);  // x, y, cos θ, sin θ
  // -179° and 179° are neighbours, not 358 apart: 2·sin(1°) in feature space.
  const auto f1 = a.features(std::vector<double>{0, 0, 179.0});
  const auto f2 = a.features(std::vector<double>{0, 0, -179.0});
  CHECK((f1 - f2).norm() == Approx(2 * std::sin(M_PI / 180)));
  CHECK(a.density(std::vector<double>{-0.9, 0.04, 180.0}) ==
        Approx(a.density(std::vector<double>{-0.9, 0.04, -180.0})));
}

TEST_CASE("silhouette: own-cluster distance excludes the point", "[kmeans]") {
  // Two tight pairs on a line: 0, 1 and 10, 11.
  PointMatrix p(4, 1);
  p << 0, 1, 10, 11;
  const std::vector<int> assignment = {0, 0, 1, 1};
  // Point 0: a = 1 (to point 1 only), b = (10 + 11) / 2 = 10.5 → s = 1 − 1/10.5.
  const double s0 = 1 - 1 / 10.5;
  const double s1 = 1 - 1 / 9.5;
  CHECK(mean_silhouette(p, assignment, 2) == Approx((s0 + s1 + s1 + s0) / 4));
  // The original tool's quirk divides by |A| including the point: a = 0.5.
  CHECK(mean_silhouette(p, assignment, 2, SilhouetteMode::kOriginalTool) ==
        Approx((2 * (1 - 0.5 / 10.5) + 2 * (1 - 0.5 / 9.5)) / 4));
  // A point alone in its cluster scores 0.
  CHECK(mean_silhouette(p, {0, 0, 0, 1}, 2) < mean_silhouette(p, assignment, 2));
}

TEST_CASE("k-means is seeded and finds well separated clusters", "[kmeans]") {
  autoexp::Rng rng(3);
  PointMatrix p(300, 2);
  for (int i = 0; i < 300; ++i) {
    const double cx = (i % 3) * 5.0;
    p(i, 0) = cx + rng.normal(0, 0.3);
    p(i, 1) = rng.normal(0, 0.3);
  }
  KMeansOptions o;
  o.k = 3;
  const KMeansResult a = kmeans(p, o);
  const KMeansResult b = kmeans(p, o);
  CHECK(a.assignment == b.assignment);
  CHECK(a.sizes == std::vector<int>{100, 100, 100});
  CHECK(mean_silhouette(p, a.assignment, 3) > 0.8);
  CHECK_THROWS_AS(kmeans(p, KMeansOptions{0}), std::invalid_argument);
}

TEST_CASE("MMVG densities: normalised integrates to 1, unnormalised peaks at 1", "[mmvg]") {
  autoexp::Rng rng(5);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 400; ++i) {
    rows.push_back({rng.normal(i % 2 ? 1.0 : -1.0, 0.2), rng.normal(0, 0.3)});
  }
  const Mmvg model = Mmvg::fit(rows, {MmvgDimension::linear("x"), MmvgDimension::linear("y")});
  REQUIRE(model.mixtures()[0].k == 2);
  const GridSpec grid{-3, 3, -3, 3, 0.02};
  const Costmap map = mmvg_costmap(model, 0, 1, {0, 0}, grid, true);
  double integral = 0;
  for (int iy = 0; iy < map.height(); ++iy) {
    for (int ix = 0; ix < map.width(); ++ix) integral += map.value(ix, iy);
  }
  CHECK(integral * grid.resolution * grid.resolution == Approx(1.0).epsilon(0.01));
  const auto& g = model.mixtures()[0].gaussians[0];
  const double peak = model.unnormalised(std::vector<double>{g.mean[0], g.mean[1]});
  CHECK(peak == Approx(0.5).epsilon(0.01));  // equal weights: 1/2 · exp(0) + the far one ≈ 0
  const auto best = map.argmax();
  CHECK(std::fabs(std::fabs(best[0]) - 1.0) < 0.1);
  // Weights by cluster size sum to one as well.
  MmvgOptions by_size;
  by_size.weights_by_size = true;
  const Mmvg sized =
      Mmvg::fit(rows, {MmvgDimension::linear("x"), MmvgDimension::linear("y")}, by_size);
  double weights = 0;
  for (const auto& gs : sized.mixtures()[0].gaussians) weights += gs.weight;
  CHECK(weights == Approx(1.0));
}

TEST_CASE("nominal dimensions are exact indices", "[mmvg]") {
  autoexp::Rng rng(9);
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 200; ++i) {
    const int object = i % 2;  // 0 = cup near x = -1, 1 = plate near x = +1
    rows.push_back({rng.normal(object == 0 ? -1.0 : 1.0, 0.1), static_cast<double>(object)});
  }
  const MmvgDimension object = MmvgDimension::nominal("object", {"cup", "plate", "bowl"});
  const Mmvg model = Mmvg::fit(rows, {MmvgDimension::linear("x"), object});
  CHECK(model.mixtures().size() == 2);
  CHECK(model.density(std::vector<double>{-1, 0}) >
        100 * model.density(std::vector<double>{-1, 1}));
  CHECK(model.density(std::vector<double>{1, 1}) > 100 * model.density(std::vector<double>{1, 0}));
  CHECK(model.density(std::vector<double>{0, 2}) == 0.0);  // "bowl" was never seen
  CHECK(model.mixture_for(std::vector<double>{0, 2}) == nullptr);
  autoexp::Rng s(1);
  const auto drawn = model.sample(s, {1});
  CHECK(drawn[1] == 1.0);
  CHECK(drawn[0] > 0.5);
  CHECK_THROWS_AS(model.sample(s, {2}), std::invalid_argument);
}

TEST_CASE("singular clusters stay finite thanks to the ridge", "[mmvg]") {
  std::vector<std::vector<double>> rows(10, std::vector<double>{0.5, 0.5});
  const Mmvg model = Mmvg::fit(rows, {MmvgDimension::linear("x"), MmvgDimension::linear("y")});
  const double d = model.density(std::vector<double>{0.5, 0.5});
  CHECK(std::isfinite(d));
  CHECK(d > 0);
  CHECK(model.mixtures()[0].k == 1);
}

TEST_CASE("seeded sampling from the mixture", "[mmvg][costmap]") {
  const Mmvg model = Mmvg::fit(grasp_clusters(false), pose_dimensions());
  autoexp::Rng a(42), b(42);
  for (int i = 0; i < 5; ++i) CHECK(model.sample(a) == model.sample(b));
  autoexp::Rng c(7);
  for (int i = 0; i < 100; ++i) {
    const auto pose = model.sample(c);
    CHECK(pose[2] > -180.0);
    CHECK(pose[2] <= 180.0);
  }
}

TEST_CASE("success costmap over the thesis's grasp positions", "[mmvg][costmap][thesis]") {
  const auto attempts = grasp_positions();
  REQUIRE(attempts.size() == 1754);
  std::vector<std::vector<double>> successes, failures;
  for (const auto& [ok, xy] : attempts) (ok ? successes : failures).push_back(xy);
  REQUIRE(successes.size() == 551);
  const Mmvg good = Mmvg::fit(successes, {MmvgDimension::linear("x"), MmvgDimension::linear("y")});
  const Mmvg bad = Mmvg::fit(failures, {MmvgDimension::linear("x"), MmvgDimension::linear("y")});
  const double prior = 551.0 / 1754.0;
  const GridSpec grid{-1.2, 1.2, -1.2, 1.2, 0.02};
  const Costmap map = mmvg_costmap(good, 0, 1, {0, 0}, grid);
  const Costmap p = success_costmap(good, bad, prior, 0, 1, {0, 0}, grid);
  // Where the costmap points, grasps did succeed more often than on average.
  const auto best = map.argmax();
  int near = 0, near_ok = 0;
  for (const auto& [ok, xy] : attempts) {
    if (std::hypot(xy[0] - best[0], xy[1] - best[1]) < 0.1) {
      ++near;
      near_ok += ok;
    }
  }
  REQUIRE(near > 10);
  CHECK(static_cast<double>(near_ok) / near > prior);
  const int ix = static_cast<int>(std::lround((best[0] - grid.x_min) / grid.resolution));
  const int iy = static_cast<int>(std::lround((best[1] - grid.y_min) / grid.resolution));
  CHECK(p.value(ix, iy) > prior);
  // Samples follow the map: the map is far higher where they fall than on average.
  autoexp::Rng rng(11);
  double at_samples = 0;
  for (int i = 0; i < 200; ++i) {
    const auto xy = map.sample(rng);
    const int sx = static_cast<int>(std::lround((xy[0] - grid.x_min) / grid.resolution));
    const int sy = static_cast<int>(std::lround((xy[1] - grid.y_min) / grid.resolution));
    at_samples +=
        map.value(std::clamp(sx, 0, map.width() - 1), std::clamp(sy, 0, map.height() - 1));
  }
  double overall = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) overall += map.value(x, y);
  }
  CHECK(at_samples / 200 > 5 * overall / (map.width() * map.height()));
}

TEST_CASE("MMVG model JSON round-trips and rejects bad input", "[mmvg][model]") {
  const Mmvg model = Mmvg::fit(grasp_clusters(false), pose_dimensions());
  const Mmvg back = Mmvg::from_json(model.to_json());
  const std::vector<double> q = {0.5, -0.2, 30};
  CHECK(back.density(q) == Approx(model.density(q)).epsilon(1e-12));
  nlohmann::json broken = model.to_json();
  broken["mixtures"][0]["gaussians"][0]["mean"] = {1, 2};
  CHECK_THROWS_WITH(Mmvg::from_json(broken), Catch::Contains("mean"));
  broken = model.to_json();
  broken.erase("dimensions");
  CHECK_THROWS_WITH(Mmvg::from_json(broken), Catch::Contains("dimensions"));
}
