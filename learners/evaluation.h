// Evaluating trained trees the way Weka's Evaluation does: per-instance predictions in the
// "-p 0" format, and (stratified, seeded) cross-validation with Weka's fold split and its
// summary text (accuracy, kappa, errors, confusion matrix; correlation for numeric classes).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "learners/classifier.h"
#include "learners/dataset.h"

namespace autoexp::learners {

/// Weka's "-p 0" block: the " inst#     actual  predicted error prediction" header and one
/// line per instance of `test` (which must have the classifier's header).
std::string weka_predictions(const Classifier& classifier, const Dataset& test);

/// Accumulated evaluation statistics (Weka's Evaluation, the parts it prints).
class Evaluation {
 public:
  explicit Evaluation(const Header& header);
  /// Adds the prediction of `classifier` for every instance of `test`.
  void evaluate(const Classifier& classifier, const Dataset& test);
  /// Adds one prediction: `distribution` as from Classifier::distribution.
  void add(const std::vector<double>& distribution, double actual, double weight);

  bool nominal() const { return nominal_; }
  double total_weight() const { return with_class_; }
  /// Percent correct (nominal class).
  double pct_correct() const;
  double correct() const { return correct_; }
  double incorrect() const { return incorrect_; }
  double kappa() const;
  /// Correlation between predicted and actual values (numeric class).
  double correlation() const;
  double mean_absolute_error() const;
  double root_mean_squared_error() const;
  /// confusion[actual][predicted] in instance weights.
  const std::vector<std::vector<double>>& confusion() const { return confusion_; }

  /// Weka's toSummaryString(): "Correctly Classified Instances ..." (nominal) or
  /// "Correlation coefficient ..." (numeric) lines.
  std::string summary_text() const;
  /// Weka's toMatrixString(): "=== Confusion Matrix ===" and the table (nominal only).
  std::string confusion_text() const;

 private:
  Header header_;
  bool nominal_;
  int classes_;
  double with_class_ = 0, unclassified_ = 0, correct_ = 0, incorrect_ = 0;
  double sum_abs_err_ = 0, sum_sqr_err_ = 0;
  double sum_prior_abs_err_ = 0, sum_prior_sqr_err_ = 0;
  double sum_class_ = 0, sum_sqr_class_ = 0, sum_predicted_ = 0, sum_sqr_predicted_ = 0,
         sum_class_predicted_ = 0;
  std::vector<double> priors_;
  double num_train_class_vals_ = 0;
  std::vector<std::vector<double>> confusion_;
  friend void set_priors(Evaluation&, const Dataset&);
};

/// Weka's setPriors: class priors from a training set (used for the relative errors).
void set_priors(Evaluation& evaluation, const Dataset& train);

/// Trains a model on a data set (used by cross-validation).
using Trainer = std::function<std::unique_ptr<Classifier>(const Dataset& train)>;

/// Weka's crossValidateModel: copies the data, shuffles it with java.util.Random(seed),
/// stratifies a nominal class, and for each fold trains on trainCV (itself shuffled) and
/// tests on testCV. Throws std::invalid_argument if folds < 2 or folds > rows.
Evaluation cross_validate(const Trainer& trainer, const Dataset& data, int folds,
                          std::int64_t seed);

}  // namespace autoexp::learners
