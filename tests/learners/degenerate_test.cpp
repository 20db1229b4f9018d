// REPTree and MMVG on degenerate input (one class, all values missing, one row, no rows,
// constant attributes, a constant numeric class), and REPTree's answers for missing values
// and nominal labels never seen in training: sensible models or one clear error, no crash.
#include <catch2/catch.hpp>

#include <cmath>

#include "learners/mmvg.h"
#include "learners/reptree.h"

using namespace autoexp::learners;

namespace {

const std::vector<Attribute> kNominalClass = {Attribute::numeric("x"),
                                              Attribute::nominal("n", {"a", "b"}),
                                              Attribute::nominal("class", {"yes", "no"})};
const std::vector<Attribute> kNumericClass = {
    Attribute::numeric("x"), Attribute::nominal("n", {"a", "b"}), Attribute::numeric("y")};

RepTreeOptions unpruned() {
  RepTreeOptions o;
  o.no_pruning = true;
  return o;
}

}  // namespace

TEST_CASE("REPTree handles degenerate data", "[reptree][degenerate]") {
  SECTION("one class") {
    Dataset d("one-class", kNominalClass);
    for (int i = 0; i < 12; ++i) d.add_row(std::vector<double>{double(i), double(i % 2), 0});
    for (const RepTreeOptions& o : {RepTreeOptions{}, unpruned()}) {
      const RepTree tree = RepTree::train(d, o);
      CHECK(tree.num_nodes() == 1);
      CHECK(tree.predict(d.row(3)) == 0);
      CHECK(tree.distribution(d.row(3))[0] == Approx(1.0));
    }
  }
  SECTION("all values missing") {
    Dataset d("missing", kNominalClass);
    for (int i = 0; i < 12; ++i) d.add_row(std::vector<double>{kMissing, kMissing, double(i % 2)});
    const RepTree tree = RepTree::train(d);
    CHECK(tree.num_nodes() == 1);
    const auto p = tree.distribution(d.row(0));
    CHECK(p[0] + p[1] == Approx(1.0));
  }
  SECTION("one row: unpruned works, pruning asks for more rows than folds") {
    Dataset d("one-row", kNominalClass);
    d.add_row(std::vector<double>{1.0, 0, 1});
    const RepTree tree = RepTree::train(d, unpruned());
    CHECK(tree.num_nodes() == 1);
    CHECK(tree.predict(d.row(0)) == 1);
    CHECK_THROWS_WITH(RepTree::train(d), Catch::Contains("more folds than instances"));
  }
  SECTION("no rows (or none with a known class) is refused, as Weka does") {
    Dataset d("empty", kNominalClass);
    CHECK_THROWS_WITH(RepTree::train(d, unpruned()),
                      Catch::Contains("at least one training row") && Catch::Contains("'empty'"));
    d.add_row(std::vector<double>{1.0, 0, kMissing});
    CHECK_THROWS_AS(RepTree::train(d), std::invalid_argument);
  }
  SECTION("constant attributes") {
    Dataset d("constant", kNominalClass);
    for (int i = 0; i < 30; ++i) d.add_row(std::vector<double>{3.0, 1, double(i % 2)});
    for (const RepTreeOptions& o : {RepTreeOptions{}, unpruned()}) {
      CHECK(RepTree::train(d, o).num_nodes() == 1);
    }
  }
  SECTION("constant numeric class") {
    Dataset d("constant-class", kNumericClass);
    for (int i = 0; i < 30; ++i) d.add_row(std::vector<double>{double(i), double(i % 2), 4.5});
    const RepTree tree = RepTree::train(d);
    CHECK(tree.num_nodes() == 1);
    CHECK(tree.predict(d.row(7)) == Approx(4.5));
  }
  SECTION("missing class values are dropped") {
    Dataset d("missing-class", kNominalClass);
    for (int i = 0; i < 40; ++i) {
      d.add_row(std::vector<double>{double(i), 0, i < 20 ? 0.0 : 1.0});
      d.add_row(std::vector<double>{double(i), 1, kMissing});
    }
    const RepTree tree = RepTree::train(d, unpruned());
    CHECK(tree.num_nodes() == 3);
    CHECK(tree.predict(std::vector<double>{2.0, 1, kMissing}) == 0);
    CHECK(tree.predict(std::vector<double>{35.0, 1, kMissing}) == 1);
  }
}

TEST_CASE("REPTree predicts for missing values and labels not seen in training", "[reptree]") {
  const std::vector<Attribute> attributes = {Attribute::nominal("colour", {"red", "green", "blue"}),
                                             Attribute::numeric("size"),
                                             Attribute::nominal("class", {"a", "b"})};
  Dataset d("unseen", attributes);
  // "blue" never occurs in training; the class follows the colour.
  for (int i = 0; i < 40; ++i) {
    d.add_row(std::vector<double>{double(i % 2), double(i), i % 2 == 0 ? 0.0 : 1.0});
  }
  const RepTree tree = RepTree::train(d, unpruned());
  REQUIRE(tree.num_nodes() > 1);
  CHECK(tree.predict(std::vector<double>{0, 5, kMissing}) == 0);
  CHECK(tree.predict(std::vector<double>{1, 5, kMissing}) == 1);
  // An unseen label takes the empty branch, which answers with its parent's class counts.
  const auto blue = tree.distribution(std::vector<double>{2, 5, kMissing});
  CHECK(blue[0] == Approx(0.5));
  // A missing value is spread over the branches by their training weights.
  const auto unknown = tree.distribution(std::vector<double>{kMissing, 5, kMissing});
  CHECK(unknown[0] == Approx(0.5));
  CHECK(unknown[0] + unknown[1] == Approx(1.0));

  // Regression: the same for a numeric class.
  Dataset r("unseen-numeric", {attributes[0], attributes[1], Attribute::numeric("y")});
  for (int i = 0; i < 40; ++i) {
    r.add_row(std::vector<double>{double(i % 2), double(i), i % 2 == 0 ? 1.0 : 3.0});
  }
  const RepTree reg = RepTree::train(r, unpruned());
  CHECK(reg.predict(std::vector<double>{0, 5, kMissing}) == Approx(1.0));
  CHECK(reg.predict(std::vector<double>{1, 5, kMissing}) == Approx(3.0));
  CHECK(reg.predict(std::vector<double>{2, 5, kMissing}) == Approx(2.0));
  CHECK(reg.predict(std::vector<double>{kMissing, 5, kMissing}) == Approx(2.0));
}

TEST_CASE("MMVG handles degenerate data", "[mmvg][degenerate]") {
  const std::vector<MmvgDimension> dims = {MmvgDimension::linear("x"),
                                           MmvgDimension::angle("theta", false)};
  SECTION("one point") {
    const Mmvg m = Mmvg::fit({{0.2, 1.0}}, dims);
    REQUIRE(m.mixtures().size() == 1);
    CHECK(m.mixtures()[0].k == 1);
    CHECK(std::isfinite(m.density(std::vector<double>{0.2, 1.0})));
    CHECK(m.unnormalised(std::vector<double>{0.2, 1.0}) == Approx(1.0));
  }
  SECTION("fewer points than kmax") {
    MmvgOptions o;
    o.kmax = 10;
    const Mmvg m = Mmvg::fit({{0.0, 0.0}, {0.01, 0.0}, {5.0, 3.0}}, dims, o);
    CHECK(m.mixtures()[0].k >= 1);
    CHECK(m.mixtures()[0].k <= 3);
    CHECK(std::isfinite(m.density(std::vector<double>{5.0, 3.0})));
  }
  SECTION("rows with missing values are skipped; none left is an error") {
    const Mmvg m = Mmvg::fit({{0.1, 0.0}, {kMissing, 0.0}, {0.3, 0.1}}, dims);
    CHECK(m.mixtures()[0].gaussians[0].size == 2);
    CHECK_THROWS_AS(Mmvg::fit({{kMissing, 0.0}}, dims), std::invalid_argument);
    CHECK_THROWS_AS(Mmvg::fit({}, dims), std::invalid_argument);
  }
  SECTION("a row of the wrong width is an error") {
    CHECK_THROWS_AS(Mmvg::fit({{0.1, 0.0}, {0.2}}, dims), std::invalid_argument);
  }
}
