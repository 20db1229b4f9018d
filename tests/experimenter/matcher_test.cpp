// Checklist and quit-hook matching in the three thesis modes.
#include <catch2/catch.hpp>

#include "experimenter/line_matcher.h"

using namespace autoexp::experimenter;

TEST_CASE("match modes compare bytes exactly", "[matcher]") {
  const MatchItem match{"m", MatchMode::kMatch, "All is well!", ""};
  const MatchItem contains{"c", MatchMode::kContains, "[Attach", ""};
  const MatchItem begins{"b", MatchMode::kBeginsWith, "Signify:", ""};
  CHECK(matches(match, "All is well!"));
  CHECK_FALSE(matches(match, "All is well! "));
  CHECK_FALSE(matches(match, "all is well!"));
  CHECK(matches(contains, "INFO [Attacher] loaded"));
  CHECK_FALSE(matches(contains, "Attach"));
  CHECK(matches(begins, "Signify: semrec init complete"));
  CHECK_FALSE(matches(begins, " Signify:"));
  CHECK_FALSE(matches(begins, "Sign"));
  const std::string binary("x\0y\xff", 4);
  CHECK(matches(MatchItem{"z", MatchMode::kContains, std::string("\0y", 2), ""}, binary));
}

TEST_CASE("checklist items tick in any order, each once", "[matcher]") {
  const std::vector<MatchItem> items{{"a", MatchMode::kContains, "alpha", ""},
                                     {"b", MatchMode::kBeginsWith, "beta", ""},
                                     {"c", MatchMode::kMatch, "gamma", ""}};
  ChecklistTracker t(items);
  CHECK(t.feed("beta first", 0.5) == std::vector<std::string>{"b"});
  CHECK_FALSE(t.complete());
  CHECK(t.missing() == std::vector<std::string>{"a", "c"});
  CHECK(t.feed("beta again", 0.6).empty());
  CHECK(t.feed("gamma", 1.0) == std::vector<std::string>{"c"});
  CHECK(t.feed("... alpha ...", 2.0) == std::vector<std::string>{"a"});
  CHECK(t.complete());
  const auto ticked = t.ticked();
  REQUIRE(ticked.size() == 3);
  CHECK(ticked[0] == std::make_pair(std::string("a"), 2.0));
  CHECK(ticked[1] == std::make_pair(std::string("b"), 0.5));
}

TEST_CASE("one line can tick several items and quit hooks report the first match", "[matcher]") {
  const std::vector<MatchItem> items{{"a", MatchMode::kContains, "ready", ""},
                                     {"b", MatchMode::kContains, "world", ""}};
  ChecklistTracker t(items);
  CHECK(t.feed("world ready", 0).size() == 2);
  CHECK(t.complete());
  const std::vector<MatchItem> hooks{{"x", MatchMode::kMatch, "boom", ""},
                                     {"y", MatchMode::kContains, "boom", ""}};
  CHECK(first_quithook(hooks, "big boom")->name == "y");
  CHECK(first_quithook(hooks, "boom")->name == "x");
  CHECK(first_quithook(hooks, "fine") == nullptr);
}
