// J48 beyond the Weka examples: thread count does not change the tree, options parse and
// fail like Weka's, degenerate data gives sensible models, missing and unseen values.
#include <catch2/catch.hpp>

#include <cmath>

#include "learners/arff.h"
#include "learners/j48.h"
#include "learners/random.h"
#include "test_data.h"

using namespace autoexp::learners;

namespace {

// A noisy table with numeric and nominal attributes and missing values.
Dataset random_table(std::size_t rows, std::uint64_t seed) {
  Dataset d("random", {Attribute::numeric("a"), Attribute::numeric("b"),
                       Attribute::nominal("c", {"x", "y", "z"}), Attribute::numeric("d"),
                       Attribute::nominal("class", {"p", "q", "r"})});
  autoexp::Rng rng(seed);
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<double> v = {rng.uniform(0, 1), std::round(rng.normal(0, 3)),
                             static_cast<double>(rng.uniform_int(0, 2)), rng.uniform(-5, 5), 0};
    int k = v[0] > 0.6 ? 1 : 0;
    if (v[2] == 2 && v[3] > 1) k = 2;
    if (rng.bernoulli(0.15)) k = static_cast<int>(rng.uniform_int(0, 2));
    v[4] = k;
    for (int a = 0; a < 4; ++a) {
      if (rng.bernoulli(0.05)) v[a] = kMissing;
    }
    d.add_row(v);
  }
  return d;
}

}  // namespace

TEST_CASE("J48 grows the same tree on any number of threads", "[j48]") {
  const Dataset data = random_table(30000, 7);
  J48Options one;
  J48Options two;
  two.threads = 2;
  const J48 a = J48::train(data, one);
  const J48 b = J48::train(data, two);
  CHECK(a.num_nodes() > 5);
  CHECK(a.to_string() == b.to_string());
}

TEST_CASE("J48 options follow Weka's rules", "[j48][options]") {
  const J48Options o = J48Options::from_weka_args({"-C", "0.1", "-M", "5", "-B", "-S"});
  CHECK(o.confidence == 0.1f);
  CHECK(o.min_objects == 5);
  CHECK(o.binary_splits);
  CHECK_FALSE(o.subtree_raising);
  CHECK(J48Options::from_weka_args(o.to_weka_args()).to_weka_args() == o.to_weka_args());
  CHECK_THROWS_WITH(J48Options::from_weka_args({"-U", "-R"}),
                    "Unpruned tree and reduced error pruning can't be selected simultaneously!");
  CHECK_THROWS_WITH(J48Options::from_weka_args({"-C", "1.5"}),
                    "Confidence has to be greater than zero and smaller than one!");
  CHECK_THROWS_WITH(J48Options::from_weka_args({"-N", "4"}), Catch::Contains("reduced error"));
  CHECK_THROWS_WITH(J48Options::from_weka_args({"-X"}), "Illegal options: -X");
  CHECK_THROWS_WITH(J48Options::from_weka_args({"-M"}), Catch::Contains("No value given for -M"));
}

TEST_CASE("J48 variants build and classify", "[j48][options]") {
  const Dataset data =
      read_arff_file((autoexp::learners::testing::testdata() / "arff" / "labor.arff").string());
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"-U"}, {"-R", "-N", "3"}, {"-B"}, {"-S"}, {"-A"}, {"-C", "0.5", "-M", "1"}}) {
    INFO(args.front());
    const J48 tree = J48::train(data, J48Options::from_weka_args(args));
    CHECK(tree.num_leaves() >= 1);
    int correct = 0;
    for (std::size_t r = 0; r < data.num_rows(); ++r) {
      const auto dist = tree.distribution(data.row(r));
      double sum = 0;
      for (double p : dist) sum += p;
      CHECK(sum == Approx(1.0));
      correct += tree.classify(data.row(r)) == static_cast<int>(data.class_value(r));
    }
    CHECK(correct > static_cast<int>(data.num_rows()) / 2);
  }
}

TEST_CASE("J48 handles degenerate data", "[j48][degenerate]") {
  const std::vector<Attribute> attributes = {Attribute::numeric("x"),
                                             Attribute::nominal("n", {"a", "b"}),
                                             Attribute::nominal("class", {"yes", "no"})};
  SECTION("one class") {
    Dataset d("one-class", attributes);
    for (int i = 0; i < 10; ++i) d.add_row(std::vector<double>{double(i), double(i % 2), 0});
    const J48 tree = J48::train(d);
    CHECK(tree.num_nodes() == 1);
    CHECK(tree.classify(d.row(0)) == 0);
    CHECK(tree.to_string().find(": yes (10.0)") != std::string::npos);
  }
  SECTION("all values missing") {
    Dataset d("missing", attributes);
    for (int i = 0; i < 10; ++i) d.add_row(std::vector<double>{kMissing, kMissing, double(i % 2)});
    const J48 tree = J48::train(d);
    CHECK(tree.num_nodes() == 1);
    CHECK(tree.distribution(d.row(0))[0] == Approx(0.5));
  }
  SECTION("one row") {
    Dataset d("one-row", attributes);
    d.add_row(std::vector<double>{1.0, 0, 1});
    const J48 tree = J48::train(d);
    CHECK(tree.num_nodes() == 1);
    CHECK(tree.classify(d.row(0)) == 1);
  }
  SECTION("no rows") {
    Dataset d("empty", attributes);
    const J48 tree = J48::train(d);
    CHECK(tree.num_nodes() == 1);
    CHECK(tree.to_string().find(": yes (0.0)") != std::string::npos);
  }
  SECTION("constant attributes") {
    Dataset d("constant", attributes);
    for (int i = 0; i < 20; ++i) d.add_row(std::vector<double>{3.0, 1, double(i % 2)});
    const J48 tree = J48::train(d);
    CHECK(tree.num_nodes() == 1);
  }
  SECTION("missing class values are ignored") {
    Dataset d("missing-class", attributes);
    for (int i = 0; i < 20; ++i) {
      d.add_row(std::vector<double>{double(i), 0, i < 10 ? 0.0 : 1.0});
      d.add_row(std::vector<double>{double(i), 1, kMissing});
    }
    const J48 tree = J48::train(d);
    CHECK(tree.num_nodes() == 3);
    CHECK(tree.classify(std::vector<double>{2.0, 0, kMissing}) == 0);
    CHECK(tree.classify(std::vector<double>{15.0, 0, kMissing}) == 1);
  }
  SECTION("numeric class is rejected") {
    Dataset d("numeric", {Attribute::numeric("x"), Attribute::numeric("y")});
    CHECK_THROWS_AS(J48::train(d), std::invalid_argument);
  }
}

TEST_CASE("J48 predicts for missing values and labels not seen in training", "[j48]") {
  Dataset d("unseen", {Attribute::nominal("colour", {"red", "green", "blue"}),
                       Attribute::numeric("size"), Attribute::nominal("class", {"a", "b"})});
  // "blue" never occurs in training.
  for (int i = 0; i < 30; ++i) {
    d.add_row(std::vector<double>{double(i % 2), double(i), i % 2 == 0 ? 0.0 : 1.0});
  }
  const J48 tree = J48::train(d);
  const auto blue = tree.distribution(std::vector<double>{2, 5, kMissing});
  CHECK(blue[0] == Approx(0.5));  // the empty branch falls back to the parent's counts
  const auto unknown = tree.distribution(std::vector<double>{kMissing, 5, kMissing});
  CHECK(unknown[0] + unknown[1] == Approx(1.0));
  CHECK(tree.classify(std::vector<double>{0, kMissing, kMissing}) == 0);
  CHECK(tree.classify(std::vector<double>{1, kMissing, kMissing}) == 1);
}
