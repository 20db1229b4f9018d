// Tests of scenario/world/task_sampler.h: the stated rules of thesis 7.1 over 10,000 seeded
// problems, the tasks of Table 7.1, shared objects, people eating out, variance input.
#include "scenario/world/task_sampler.h"

#include <catch2/catch.hpp>

#include <map>

using namespace autoexp::scenario;

namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase instance = KnowledgeBase::load(KnowledgeBase::default_dir());
  return instance;
}

Problem problem_of_seed(std::uint64_t campaign, std::uint64_t i) {
  autoexp::Rng rng(autoexp::stream_seed(autoexp::episode_seed(campaign, i), "problem"));
  return sample_problem(kb(), rng);
}

}  // namespace

TEST_CASE("world: 10,000 sampled problems follow the stated rules", "[world][sampler]") {
  int workday_bd = 0, workday_bd_both = 0, weekend = 0, weekend_both = 0;
  int workday_lunch = 0, workday_lunch_both = 0, nobody = 0;
  std::map<std::string, int> days, meals, alone;
  for (std::uint64_t i = 0; i < 10000; ++i) {
    const Problem p = problem_of_seed(42, i);
    ++days[p.day];
    ++meals[p.meal];
    if (p.attendants.empty()) ++nobody;
    const bool both = p.attendants.size() == 2;
    if (p.attendants.size() == 1) ++alone[p.attendants[0]];
    if (kb().day_type(p.day) == "weekend") {
      ++weekend;
      weekend_both += both;
    } else if (p.meal == "lunch") {
      ++workday_lunch;
      workday_lunch_both += both;
    } else {
      ++workday_bd;
      workday_bd_both += both;
    }
  }
  CHECK(nobody == 0);
  CHECK(workday_lunch_both == 0);
  CHECK(workday_lunch > 1000);
  CHECK(static_cast<double>(workday_bd_both) / workday_bd == Approx(0.2).margin(0.02));
  CHECK(static_cast<double>(weekend_both) / weekend == Approx(0.5).margin(0.02));
  CHECK(days.size() == 7);
  for (const auto& [day, n] : days) CHECK(n == Approx(10000.0 / 7).epsilon(0.1));
  for (const auto& [meal, n] : meals) CHECK(n == Approx(10000.0 / 3).epsilon(0.1));
  CHECK(alone["mary"] == Approx(alone["tim"]).epsilon(0.1));
}

TEST_CASE("world: sampling is reproducible from the seed", "[world][sampler]") {
  for (std::uint64_t i = 0; i < 50; ++i) {
    const Problem a = problem_of_seed(7, i), b = problem_of_seed(7, i);
    CHECK(to_json(a) == to_json(b));
  }
  int differ = 0;
  for (std::uint64_t i = 0; i < 50; ++i)
    differ += to_json(problem_of_seed(7, i)) != to_json(problem_of_seed(8, i));
  CHECK(differ > 25);
}

TEST_CASE("world: Mary's Wednesday breakfast gives the tasks of Table 7.1", "[world][sampler]") {
  const Problem p{{"mary"}, "wednesday", "breakfast", "meal_table"};
  const auto tasks = tasks_for(kb(), p);
  REQUIRE(tasks.size() == 3);
  CHECK(tasks[0].object.type == "plate");
  CHECK(tasks[0].destination.regions == std::vector<std::string>{"center"});
  CHECK(tasks[1].object.type == "butter_knife");
  CHECK(tasks[1].destination.regions == std::vector<std::string>{"left"});
  CHECK(tasks[2].object.type == "cup");
  CHECK(tasks[2].destination.regions == std::vector<std::string>{"right", "behind"});
  for (const auto& t : tasks) {
    CHECK(t.destination.seat == "meal_table_seat_1");
    CHECK(t.destination.person == "mary");
  }
  CHECK(to_string(tasks[0].object) == "(an object (:type \"Plate\"))");
  CHECK(to_string(tasks[2].destination).find("(:rightof :seat) (:behind :seat)") !=
        std::string::npos);
}

TEST_CASE("world: shared food is set once, people eating out get nothing", "[world][sampler]") {
  const auto weekend = tasks_for(kb(), {{"mary", "tim"}, "sunday", "breakfast", "meal_table"});
  std::map<std::string, int> count;
  for (const auto& t : weekend) ++count[t.object.type];
  CHECK(count["bowl"] == 2);
  CHECK(count["cup"] == 2);
  CHECK(count["muesli_box"] == 1);
  CHECK(count["milk_box"] == 1);
  CHECK(weekend.size() == 8);
  for (const auto& t : weekend) {
    if (t.object.type == "milk_box") CHECK(t.destination.anywhere);
  }
  CHECK(tasks_for(kb(), {{"tim"}, "monday", "lunch", "meal_table"}).empty());
  const auto lunch = tasks_for(kb(), {{"mary", "tim"}, "monday", "lunch", "meal_table"});
  CHECK(lunch.size() == 2);  // Mary's soup; Tim eats out
}

TEST_CASE("world: problems come from the task variance, bad values name the field",
          "[world][sampler]") {
  autoexp::Rng rng(1);
  const auto p = problem_from_variance(
      kb(), {{"attendants", {"tim", "mary"}}, {"dayoftheweek", "friday"}, {"mealtime", "dinner"}},
      rng);
  CHECK(p.attendants == std::vector<std::string>{"mary", "tim"});
  CHECK(p.day == "friday");
  CHECK(p.meal == "dinner");
  const auto partial = problem_from_variance(kb(), {{"mealtime", "lunch"}}, rng);
  CHECK(partial.meal == "lunch");
  CHECK_FALSE(partial.attendants.empty());
  auto message = [&](const nlohmann::json& v) {
    try {
      problem_from_variance(kb(), v, rng);
    } catch (const ProblemError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(message({{"attendants", {"bob"}}}).find("variance.attendants[0]") != std::string::npos);
  CHECK(message({{"dayoftheweek", "someday"}}).find("variance.dayoftheweek") != std::string::npos);
  CHECK(message({{"mealtime", 3}}).find("variance.mealtime") != std::string::npos);
  CHECK(message({{"attendants", nlohmann::json::array()}}).find("empty") != std::string::npos);
  CHECK_THROWS_AS(tasks_for(kb(), {{"mary"}, "wednesday", "brunch", "meal_table"}), ProblemError);
}
