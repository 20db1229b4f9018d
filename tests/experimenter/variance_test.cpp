// Task variance: determinism in the seed, the documented seed derivation, and the shape of
// every distribution checked statistically with fixed seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "experimenter/experiment_parser.h"
#include "experimenter/variance.h"
#include "learners/random.h"

using namespace autoexp::experimenter;

namespace {

std::vector<TaskVariance> variances() {
  return parse_experiment(
             "workers: [{command: w}]\n"
             "task-variances:\n"
             "  people:\n"
             "    label: People\n"
             "    value-type: [multiple-choice]\n"
             "    items: [[A, a], [B, b], [C, c], [D, d]]\n"
             "    allow-empty: false\n"
             "    default: [b]\n"
             "  mean1:\n"
             "    label: One on average\n"
             "    value-type: [multiple-choice]\n"
             "    items: [[A, a], [B, b], [C, c], [D, d]]\n"
             "    allow-empty: true\n"
             "    mean-amount: 1\n"
             "    default: []\n"
             "  day:\n"
             "    label: Day\n"
             "    value-type: [choice]\n"
             "    items: [[Mo, mo], [Tu, tu], [We, we]]\n"
             "    default: [tu]\n"
             "  uniform:\n"
             "    label: U\n"
             "    value-type: [percentage, range]\n"
             "    value-range: [0, 3]\n"
             "    default: [1, 1]\n"
             "  normal:\n"
             "    label: N\n"
             "    value-type: [percentage, range]\n"
             "    value-range: [0, 6]\n"
             "    default: 2\n"
             "    distribution: normal\n"
             "  seats:\n"
             "    label: Seats\n"
             "    value-type: [integer, range]\n"
             "    value-range: [1, 4]\n"
             "    default: [1, 2]\n",
             "v.yaml")
      .variances;
}

}  // namespace

TEST_CASE("episode seeds are the documented SplitMix64 sequence", "[variance][seed]") {
  std::uint64_t state = 42;
  for (std::uint64_t i = 0; i < 5; ++i)
    CHECK(autoexp::episode_seed(42, i) == autoexp::splitmix64(state));
  // Known value of SplitMix64 from seed 0 (reference output of the algorithm).
  CHECK(autoexp::episode_seed(0, 0) == 0xE220A8397B1DCDAFULL);
  std::set<std::uint64_t> distinct;
  for (std::uint64_t i = 0; i < 10000; ++i) distinct.insert(autoexp::episode_seed(7, i));
  CHECK(distinct.size() == 10000);
}

TEST_CASE("the same seed gives the same variance with sorted keys", "[variance]") {
  const auto v = variances();
  const auto a = sample_variance(v, 123, {});
  const auto b = sample_variance(v, 123, {});
  CHECK(a == b);
  CHECK(a.dump() == b.dump());
  CHECK(a.dump().find("{\"day\":") == 0);
  bool differs = false;
  for (std::uint64_t s = 0; s < 20 && !differs; ++s) differs = sample_variance(v, s, {}) != a;
  CHECK(differs);
}

TEST_CASE("distributions have the documented shape", "[variance]") {
  const auto v = variances();
  const int n = 20000;
  int within_one_sigma = 0, people_empty = 0, uniform_low_third = 0;
  double mean1_total = 0, normal_sum = 0;
  std::map<std::string, int> days;
  std::map<std::int64_t, int> seats;
  for (int i = 0; i < n; ++i) {
    const auto x = sample_variance(v, autoexp::episode_seed(99, i), {});
    const double u = x["uniform"].get<double>();
    REQUIRE(u >= 0);
    REQUIRE(u < 3);
    if (u < 1) ++uniform_low_third;
    const double z = x["normal"].get<double>();
    REQUIRE(z >= 0);
    REQUIRE(z < 6);
    normal_sum += z;
    if (std::abs(z - 3) < 1) ++within_one_sigma;  // sigma = width / 6 = 1
    if (x["people"].empty()) ++people_empty;
    mean1_total += static_cast<double>(x["mean1"].size());
    ++days[x["day"].get<std::string>()];
    ++seats[x["seats"].get<std::int64_t>()];
  }
  CHECK(people_empty == 0);                            // allow-empty: false
  CHECK(mean1_total / n == Approx(1.0).margin(0.03));  // mean-amount: 1
  CHECK(uniform_low_third / double(n) == Approx(1.0 / 3).margin(0.015));
  CHECK(normal_sum / n == Approx(3.0).margin(0.03));
  // A normal truncated at ±3 sigma keeps 68.3% / 99.73% within one sigma.
  CHECK(within_one_sigma / double(n) == Approx(0.6827 / 0.9973).margin(0.015));
  for (const auto& d : {"mo", "tu", "we"})
    CHECK(days[d] / double(n) == Approx(1.0 / 3).margin(0.015));
  REQUIRE(seats.size() == 4);
  for (const auto& [k, count] : seats) CHECK(count / double(n) == Approx(0.25).margin(0.015));
}

TEST_CASE("without variance the defaults are used and --set overrides one variance", "[variance]") {
  const auto v = variances();
  const auto d = sample_variance(v, 5, {true, {}});
  CHECK(d["day"] == "tu");
  CHECK(d["people"] == nlohmann::json::array({"b"}));
  CHECK(d["mean1"] == nlohmann::json::array());
  CHECK(d["uniform"] == 1.0);
  CHECK(d["normal"] == 2.0);
  const auto seat = d["seats"].get<int>();
  CHECK((seat == 1 || seat == 2));  // a default range draws within it

  const auto o =
      sample_variance(v, 5, {false, {{"people", "c,a"}, {"seats", "3"}, {"uniform", "2.5"}}});
  CHECK(o["people"] == nlohmann::json::array({"a", "c"}));
  CHECK(o["seats"] == 3);
  CHECK(o["uniform"] == 2.5);
  CHECK(o["day"] == sample_variance(v, 5, {})["day"]);  // the others are unchanged

  CHECK_THROWS_WITH(validate_overrides(v, {{"dy", "mo"}}),
                    Catch::Contains("no such task variance; expected one of people"));
  CHECK_THROWS_WITH(validate_overrides(v, {{"day", "fr"}}),
                    Catch::Contains("expected one of mo, tu, we"));
  CHECK_THROWS_WITH(validate_overrides(v, {{"seats", "9"}}),
                    Catch::Contains("outside value-range"));
  CHECK_THROWS_WITH(validate_overrides(v, {{"seats", "1.5"}}), Catch::Contains("not an integer"));
  CHECK_THROWS_WITH(validate_overrides(v, {{"people", ""}}),
                    Catch::Contains("allow-empty is false"));
}
