// What `autoexp tree` and `autoexp mmvg` do, as library functions that return the text the
// command prints (so the command line stays thin and the behaviour is testable).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace autoexp::learners {

/// `autoexp tree`: train (or load) a J48 or REPTree model and report on it like Weka.
struct TreeCommand {
  std::string algorithm = "j48";          ///< "j48" or "reptree"
  std::string arff;                       ///< training data (required unless `model` is set)
  std::vector<std::string> weka_options;  ///< e.g. {"-C", "0.25", "-M", "2"}
  std::string class_attribute;            ///< class by name or 1-based index; "" = last
  bool print = false;                     ///< print the model (also when nothing else asked)
  int cv_folds = 0;                       ///< > 1: stratified cross-validation on `arff`
  std::int64_t seed = 1;                  ///< cross-validation seed (Weka's -s)
  std::string test_arff;                  ///< evaluate on this test set
  bool predictions = false;               ///< per-instance predictions (Weka's -p 0)
  std::string save;                       ///< write the model to this JSON file
  std::string model;                      ///< use this saved model instead of training
  int threads = 1;                        ///< J48 growing threads
};

/// Runs the tree command; returns what it prints. Throws std::invalid_argument, ArffError or
/// ModelFileError on bad input (nothing is written then).
std::string run_tree_command(const TreeCommand& command);

/// `autoexp mmvg`: fit an MMVG on columns of a CSV (or JSON-lines) table.
struct MmvgCommand {
  std::string csv;                 ///< table with a header line
  std::string jsonl;               ///< or: one JSON array per line ...
  std::vector<std::string> names;  ///< ... with these column names
  /// Columns as NAME[:KIND], KIND = linear (default), angle (radians), angle-deg, nominal.
  std::vector<std::string> columns;
  std::vector<std::string> where;  ///< keep rows with NAME=VALUE (all must hold)
  int kmax = 0;                    ///< 0 = default (10; 5 with original_tool)
  std::uint64_t seed = 1;
  std::string weights = "equal";   ///< "equal" (thesis) or "size"
  bool original_tool = false;      ///< the thesis tool's compatibility mode
  std::string save;                ///< write the model to this JSON file
  std::string costmap;             ///< write a PGM costmap of the first two columns here
  std::string grid;                ///< "xmin,xmax,ymin,ymax,resolution"
  std::vector<std::string> fixed;  ///< NAME=VALUE for the other columns of the costmap
  bool unnormalised = false;       ///< costmap of the thesis's unnormalised form
  int samples = 0;                 ///< print this many seeded samples
};

/// Runs the MMVG command; returns what it prints (throws std::invalid_argument etc.).
std::string run_mmvg_command(const MmvgCommand& command);

}  // namespace autoexp::learners
