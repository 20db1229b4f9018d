// Prints build times of J48 and REPTree on the generated benchmark table (and writes the
// table as ARFF, with our printed trees, for compare_weka.sh), and the MMVG fit time.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>

#include "bench/learners/synthetic_data.h"
#include "learners/arff.h"
#include "learners/j48.h"
#include "learners/mmvg.h"
#include "learners/reptree.h"

using namespace autoexp::learners;

namespace {

template <typename F>
double seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// CPU seconds of the process (less disturbed by other jobs on a shared machine than wall time).
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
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
  int threads = 1;
  std::size_t points = 100000;
  std::string out_dir;
  bool skip_trees = false;
  bool skip_mmvg = false;
  bool skip_reptree = false;
  app.add_option("--rows", rows, "rows of the tree benchmark table");
  app.add_option("--missing", missing, "fraction of missing values per attribute");
  app.add_option("--seed", seed, "generator seed");
  app.add_option("--repeats", repeats, "timed repetitions (the best is reported)");
  app.add_option("--out", out_dir, "write bench.arff and our trees into this folder");
  app.add_option("--threads", threads, "J48 growing threads");
  app.add_option("--points", points, "MMVG points");
  app.add_flag("--skip-trees", skip_trees, "only the MMVG benchmark");
  app.add_flag("--skip-mmvg", skip_mmvg, "only the tree benchmarks");
  app.add_flag("--skip-reptree", skip_reptree, "no REPTree benchmark");
  CLI11_PARSE(app, argc, argv);

  // MMVG: 4-D points (x, y, theta as an angle, a fourth linear parameter), kmax 10.
  if (!skip_mmvg) {
    const auto rows = bench::mmvg_benchmark_points(points, 4, seed);
    const std::vector<MmvgDimension> dims = {MmvgDimension::linear("x"), MmvgDimension::linear("y"),
                                             MmvgDimension::angle("theta", false),
                                             MmvgDimension::linear("p")};
    MmvgOptions o;
    o.kmax = 10;
    double best = 1e300, best_cpu = 1e300;
    Mmvg model;
    for (int i = 0; i < repeats; ++i) {
      const double cpu = cpu_seconds();
      best = std::min(best, seconds([&] { model = Mmvg::fit(rows, dims, o); }));
      best_cpu = std::min(best_cpu, cpu_seconds() - cpu);
    }
    std::printf("MMVG fit: %zu 4-D points, kmax 10: %.3f s (best of %d; cpu %.3f s), k = %d\n",
                points, best, repeats, best_cpu, model.mixtures()[0].k);
  }
  if (skip_trees) return 0;

  Dataset data;
  const double generate = seconds([&] { data = bench::tree_benchmark_data(rows, missing, seed); });
  std::printf("data: %zu rows, %d attributes, %.0f%% missing, generated in %.2f s\n",
              data.num_rows(), data.num_attributes(), missing * 100, generate);
  if (!out_dir.empty()) write_arff_file(data, out_dir + "/bench.arff");

  double best_j48 = 1e300, best_rep = 1e300, cpu_j48 = 1e300, cpu_rep = 1e300;
  J48 j48;
  RepTree rep;
  J48Options j48_options;
  j48_options.threads = threads;
  for (int i = 0; i < repeats; ++i) {
    double cpu = cpu_seconds();
    best_j48 = std::min(best_j48, seconds([&] { j48 = J48::train(data, j48_options); }));
    cpu_j48 = std::min(cpu_j48, cpu_seconds() - cpu);
    if (skip_reptree) continue;
    cpu = cpu_seconds();
    best_rep = std::min(best_rep, seconds([&] { rep = RepTree::train(data); }));
    cpu_rep = std::min(cpu_rep, cpu_seconds() - cpu);
  }
  std::printf(
      "J48 (-C 0.25 -M 2, %d thread%s): %.3f s (best of %d; cpu %.3f s), %d leaves, size %d\n",
      threads, threads == 1 ? "" : "s", best_j48, repeats, cpu_j48, j48.num_leaves(),
      j48.num_nodes());
  if (!skip_reptree) {
    std::printf("REPTree (defaults): %.3f s (best of %d; cpu %.3f s), size %d\n", best_rep, repeats,
                cpu_rep, rep.num_nodes());
  }
  if (!out_dir.empty()) {
    write(out_dir + "/ours.j48.txt", j48.to_string());
    if (!skip_reptree) write(out_dir + "/ours.reptree.txt", rep.to_string().substr(1) + "\n");
  }
  return 0;
}
