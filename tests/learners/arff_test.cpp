// ARFF reading and writing: everything Weka's examples use, round trips, and malformed
// input rejected with file, line and column. Also data sets built from named rows.
#include <catch2/catch.hpp>

#include <sstream>

#include "learners/arff.h"
#include "test_data.h"

using namespace autoexp::learners;
using autoexp::learners::testing::testdata;

TEST_CASE("all of Weka's example files load", "[arff]") {
  const auto names = testing::arff_names();
  REQUIRE(names.size() == 18);
  for (const auto& name : names) {
    INFO(name);
    const Dataset d = read_arff_file((testdata() / "arff" / (name + ".arff")).string());
    CHECK(d.num_rows() > 0);
    CHECK(d.class_index() == d.num_attributes() - 1);
  }
  const Dataset labor = read_arff_file((testdata() / "arff" / "labor.arff").string());
  CHECK(labor.relation() == "labor-neg-data");
  CHECK(labor.num_rows() == 57);
  CHECK(labor.attribute(0).name == "duration");
  CHECK(labor.missing(0, 0) == false);
  CHECK(labor.missing(0, 3));
}

TEST_CASE("ARFF syntax: comments, quotes, braces, missing, sparse, weights", "[arff]") {
  const std::string text =
      "% a comment\n"
      "@RELATION 'my relation'\n"
      "\n"
      "@attribute 'name with spaces' NUMERIC\n"
      "@attribute \"it's\" {'a b', \"c,d\", plain, 'q\\'uote'}\n"
      "@attribute n integer % trailing comment\n"
      "@attribute r real\n"
      "@DATA\n"
      "1.5, 'a b', 3, 4e2\n"
      "?,\"c,d\",?,-0.5 % comment\n"
      "2,plain,7,1, {0.5}\n"
      "{0 9, 1 'q\\'uote'}\n";
  const Dataset d = parse_arff(text, "inline.arff");
  CHECK(d.relation() == "my relation");
  REQUIRE(d.num_attributes() == 4);
  CHECK(d.attribute(0).name == "name with spaces");
  CHECK(d.attribute(1).name == "it's");
  CHECK(d.attribute(1).values == std::vector<std::string>{"a b", "c,d", "plain", "q'uote"});
  REQUIRE(d.num_rows() == 4);
  CHECK(d.value(0, 3) == 400);
  CHECK(d.missing(1, 0));
  CHECK(d.value(1, 1) == 1);
  CHECK(d.weight(2) == 0.5);
  CHECK(d.value(3, 0) == 9);
  CHECK(d.value(3, 1) == 3);
  CHECK(d.value(3, 2) == 0);  // sparse: absent means 0

  // Write and read back: the same data.
  std::ostringstream out;
  write_arff(d, out);
  const Dataset back = parse_arff(out.str(), "back.arff");
  CHECK(back.header() == d.header());
  REQUIRE(back.num_rows() == d.num_rows());
  for (std::size_t r = 0; r < d.num_rows(); ++r) {
    for (int a = 0; a < d.num_attributes(); ++a) {
      if (d.missing(r, a)) {
        CHECK(back.missing(r, a));
      } else {
        CHECK(back.value(r, a) == d.value(r, a));
      }
    }
    CHECK(back.weight(r) == d.weight(r));
  }
}

TEST_CASE("malformed ARFF is reported with line and column", "[arff]") {
  auto error = [](const std::string& text) {
    try {
      parse_arff(text, "bad.arff");
    } catch (const ArffError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error("@relation r\n@attribute s string\n@data\n") ==
        "bad.arff:2:14: attribute 's': string attributes are not supported (use numeric or "
        "nominal)");
  CHECK(error("@relation r\n@attribute d date 'yyyy'\n@data\n").find("date attributes") !=
        std::string::npos);
  CHECK(error("@relation r\n@attribute a numeric\n@data\n1,2\n") ==
        "bad.arff:4:3: too many values: expected 1");
  CHECK(error("@relation r\n@attribute a numeric\n@attribute b numeric\n@data\n1\n") ==
        "bad.arff:5:2: premature end of line: 1 values, expected 2");
  CHECK(error("@relation r\n@attribute a numeric\n@data\nx\n") ==
        "bad.arff:4:1: expected a number for numeric attribute 'a', got 'x'");
  CHECK(error("@relation r\n@attribute a {u,v}\n@data\nw\n") ==
        "bad.arff:4:1: 'w' is not a label of nominal attribute 'a'");
  CHECK(error("@relation r\n@attribute a {u,v\n@data\n") ==
        "bad.arff:2:18: expected ',' or '}' in the nominal list");
  CHECK(error("@relation r\n@attribute a numeric\n") ==
        "bad.arff:3:1: premature end of file: no @data section");
  CHECK(error("@attribute a numeric\n") == "bad.arff:1:1: @attribute before @relation");
  CHECK(error("@relation r\n@attribute 'a numeric\n") ==
        "bad.arff:2:12: unterminated quoted string (missing ')");
  CHECK(error("@relation r\n@attribute a numeric\n@attribute a numeric\n@data\n") ==
        "bad.arff:3:12: attribute 'a' declared twice");
  CHECK_THROWS_WITH(read_arff_file("/no/such/file.arff"), Catch::Contains("cannot open"));
}

TEST_CASE("data sets from rows of named values", "[dataset]") {
  std::vector<NamedRow> rows = {
      {{"arm", std::string("left")}, {"distance", 0.5}, {"outcome", std::string("success")}},
      {{"arm", std::string("right")}, {"distance", 0.9}, {"outcome", std::string("failed")}},
      {{"distance", 0.7}, {"outcome", std::string("success")}},
  };
  NamedRowsOptions options;
  options.relation = "pick";
  options.class_attribute = "outcome";
  const Dataset d = dataset_from_named_rows(rows, options);
  REQUIRE(d.num_attributes() == 3);
  CHECK(d.attribute(0).name == "arm");
  CHECK(d.attribute(0).values == std::vector<std::string>{"left", "right"});
  CHECK(d.attribute(1).is_numeric());
  CHECK(d.class_attribute().name == "outcome");
  CHECK(d.class_attribute().values == std::vector<std::string>{"failed", "success"});
  CHECK(d.missing(2, 0));
  CHECK(d.value(1, 2) == 0);

  options.declared = {Attribute::nominal("outcome", {"success", "failed", "timeout"})};
  const Dataset declared = dataset_from_named_rows(rows, options);
  CHECK(declared.class_attribute().values.size() == 3);
  CHECK(declared.value(1, declared.class_index()) == 1);

  rows.push_back({{"distance", std::string("far")}, {"outcome", std::string("success")}});
  CHECK_THROWS_WITH(dataset_from_named_rows(rows, options),
                    "named rows: attribute 'distance' has numbers (row 0) and labels (row 3)");
  options.class_attribute = "nothing";
  CHECK_THROWS_AS(dataset_from_named_rows(rows, options), std::invalid_argument);
}
