// Prints build times of J48 and REPTree on the generated benchmark table (and writes the
// table as ARFF, with our printed trees, for compare_weka.sh), and the MMVG fit time.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/learners/synthetic_data.h"
#include "learners/arff.h"
#include "learners/j48.h"
#include "learners/reptree.h"

using namespace autoexp::learners;

namespace {

template <typename F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"learners benchmark"};
  std::size_t rows = 200000;
  double missing = 0.05;
  std::uint64_t seed = 1;
  int repeats = 3;
  std::string out_dir;
  app.add_option("--rows", rows, "rows of the tree benchmark table");
  app.add_option("--missing", missing, "fraction of missing values per attribute");
  app.add_option("--seed", seed, "generator seed");
  app.add_option("--repeats", repeats, "timed repetitions (the best is reported)");
  app.add_option("--out", out_dir, "write bench.arff and our trees into this folder");
  CLI11_PARSE(app, argc, argv);

  Dataset data;
  const double generate = seconds([&] { data = bench::tree_benchmark_data(rows, missing, seed); });
  std::printf("data: %zu rows, %d attributes, %.0f%% missing, generated in %.2f s\n",
              data.num_rows(), data.num_attributes(), missing * 100, generate);
  if (!out_dir.empty()) write_arff_file(data, out_dir + "/bench.arff");

  double best_j48 = 1e300, best_rep = 1e300;
  J48 j48;
  RepTree rep;
  for (int i = 0; i < repeats; ++i) {
    best_j48 = std::min(best_j48, seconds([&] { j48 = J48::train(data); }));
    best_rep = std::min(best_rep, seconds([&] { rep = RepTree::train(data); }));
  }
  std::printf("J48 (-C 0.25 -M 2): %.3f s (best of %d), %d leaves, size %d\n", best_j48, repeats,
              j48.num_leaves(), j48.num_nodes());
  std::printf("REPTree (defaults): %.3f s (best of %d), size %d\n", best_rep, repeats,
              rep.num_nodes());
  if (!out_dir.empty()) {
    write(out_dir + "/ours.j48.txt", j48.to_string());
    write(out_dir + "/ours.reptree.txt", rep.to_string().substr(1) + "\n");
  }
  return 0;
}
