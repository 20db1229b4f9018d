// Weka-compatible evaluation: predictions text, statistics, cross-validation.
#include "learners/evaluation.h"

#include <cmath>
#include <stdexcept>

#include "learners/internal/c45_distribution.h"
#include "learners/internal/weka_folds.h"
#include "learners/internal/weka_text.h"

namespace autoexp::learners {

using internal::pad_left;
using internal::weka_double_to_string;

std::string weka_predictions(const Classifier& classifier, const Dataset& test) {
  const bool nominal = test.class_attribute().is_nominal();
  std::string text = nominal ? " inst#     actual  predicted error prediction\n"
                             : " inst#     actual  predicted      error\n";
  const int width = 10;
  const int precision = 3;
  const int klass = test.class_index();
  const Attribute& class_attr = test.class_attribute();
  for (std::size_t r = 0; r < test.num_rows(); ++r) {
    std::vector<double> values = test.row(r);
    const double actual = values[klass];
    values[klass] = kMissing;
    const double predicted = classifier.predict(values);
    std::string line = pad_left(std::to_string(r + 1), 6);
    if (!nominal) {
      line += ' ';
      line += (is_missing(actual) ? pad_left("?", width)
                                  : weka_double_to_string(actual, width, precision));
      line += ' ';
      line += (is_missing(predicted) ? pad_left("?", width)
                                     : weka_double_to_string(predicted, width, precision));
      line += ' ';
      line += (is_missing(predicted) || is_missing(actual)
                   ? pad_left("?", width)
                   : weka_double_to_string(predicted - actual, width, precision));
    } else {
      // Java's (int) of a missing (NaN) class is 0, hence "1:?".
      const int actual_index = is_missing(actual) ? 0 : static_cast<int>(actual);
      const std::string actual_text =
          is_missing(actual) ? "?" : internal::weka_quote(class_attr.values[actual_index]);
      line += ' ';
      line += pad_left(std::to_string(actual_index + 1) + ":" + actual_text, width);
      if (is_missing(predicted)) {
        line += ' ';
        line += pad_left("?", width);
      } else {
        const int p = static_cast<int>(predicted);
        line += ' ';
        line += pad_left(std::to_string(p + 1) + ":" + class_attr.values[p], width);
      }
      const bool wrong = !is_missing(predicted) && !is_missing(actual) &&
                         static_cast<int>(predicted) != actual_index;
      line += wrong ? "   +  " : "      ";
      if (is_missing(predicted)) {
        line += " ?";
      } else {
        const std::vector<double> dist = classifier.distribution(values);
        line += ' ';
        line += internal::weka_double_to_string(dist[static_cast<int>(predicted)], precision);
      }
    }
    line += " \n";
    text += line;
  }
  return text;
}

Evaluation::Evaluation(const Header& header)
    : header_(header),
      nominal_(header.class_attribute().is_nominal()),
      classes_(header.num_classes()),
      priors_(classes_, 0.0) {
  confusion_.assign(nominal_ ? classes_ : 0, std::vector<double>(nominal_ ? classes_ : 0, 0.0));
}

void set_priors(Evaluation& e, const Dataset& train) {
  if (!e.nominal_) {
    // Weka uses the training mean as the numeric prior.
    double sum = 0, weights = 0;
    for (std::size_t r = 0; r < train.num_rows(); ++r) {
      if (is_missing(train.class_value(r))) continue;
      sum += train.class_value(r) * train.weight(r);
      weights += train.weight(r);
    }
    e.priors_[0] = sum;
    e.num_train_class_vals_ = weights;
    return;
  }
  for (int c = 0; c < e.classes_; ++c) e.priors_[c] = 1;
  e.num_train_class_vals_ = e.classes_;
  for (std::size_t r = 0; r < train.num_rows(); ++r) {
    if (is_missing(train.class_value(r))) continue;
    e.priors_[static_cast<int>(train.class_value(r))] += train.weight(r);
    e.num_train_class_vals_ += train.weight(r);
  }
}

void Evaluation::add(const std::vector<double>& dist, double actual, double weight) {
  if (is_missing(actual)) return;
  std::vector<double> predicted(classes_, 0.0), truth(classes_, 0.0);
  if (nominal_) {
    int predicted_class = -1;
    double best = 0;
    for (int c = 0; c < classes_; ++c) {
      if (dist[c] > best) {
        predicted_class = c;
        best = dist[c];
      }
    }
    with_class_ += weight;
    if (predicted_class < 0) {
      unclassified_ += weight;
      return;
    }
    predicted = dist;
    truth[static_cast<int>(actual)] = 1.0;
    confusion_[static_cast<int>(actual)][predicted_class] += weight;
    if (predicted_class != static_cast<int>(actual)) {
      incorrect_ += weight;
    } else {
      correct_ += weight;
    }
  } else {
    const double p = dist.empty() ? kMissing : dist[0];
    with_class_ += weight;
    if (is_missing(p)) {
      unclassified_ += weight;
      return;
    }
    sum_class_ += weight * actual;
    sum_sqr_class_ += weight * actual * actual;
    sum_class_predicted_ += weight * actual * p;
    sum_predicted_ += weight * p;
    sum_sqr_predicted_ += weight * p * p;
    predicted[0] = p;
    truth[0] = actual;
  }
  // Weka's updateNumericScores.
  double sum_abs = 0, sum_sqr = 0, prior_abs = 0, prior_sqr = 0;
  for (int c = 0; c < classes_; ++c) {
    double diff = predicted[c] - truth[c];
    sum_abs += std::fabs(diff);
    sum_sqr += diff * diff;
    diff = (priors_[c] / num_train_class_vals_) - truth[c];
    prior_abs += std::fabs(diff);
    prior_sqr += diff * diff;
  }
  sum_abs_err_ += weight * sum_abs / classes_;
  sum_sqr_err_ += weight * sum_sqr / classes_;
  sum_prior_abs_err_ += weight * prior_abs / classes_;
  sum_prior_sqr_err_ += weight * prior_sqr / classes_;
}

void Evaluation::evaluate(const Classifier& classifier, const Dataset& test) {
  const int klass = test.class_index();
  for (std::size_t r = 0; r < test.num_rows(); ++r) {
    std::vector<double> values = test.row(r);
    const double actual = values[klass];
    values[klass] = kMissing;
    if (nominal_) {
      add(classifier.distribution(values), actual, test.weight(r));
    } else {
      add({classifier.predict(values)}, actual, test.weight(r));
    }
  }
}

double Evaluation::pct_correct() const { return 100 * correct_ / with_class_; }

double Evaluation::kappa() const {
  const std::size_t n = confusion_.size();
  std::vector<double> rows(n, 0.0), columns(n, 0.0);
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      rows[i] += confusion_[i][j];
      columns[j] += confusion_[i][j];
      sum += confusion_[i][j];
    }
  }
  double correct = 0, chance = 0;
  for (std::size_t i = 0; i < n; ++i) {
    chance += rows[i] * columns[i];
    correct += confusion_[i][i];
  }
  chance /= (sum * sum);
  correct /= sum;
  return chance < 1 ? (correct - chance) / (1 - chance) : 1;
}

double Evaluation::correlation() const {
  const double n = with_class_ - unclassified_;
  const double var_actual = sum_sqr_class_ - sum_class_ * sum_class_ / n;
  const double var_predicted = sum_sqr_predicted_ - sum_predicted_ * sum_predicted_ / n;
  const double var_product = sum_class_predicted_ - sum_class_ * sum_predicted_ / n;
  if (var_actual * var_predicted <= 0) return 0.0;
  return var_product / std::sqrt(var_actual * var_predicted);
}

double Evaluation::mean_absolute_error() const {
  return sum_abs_err_ / (with_class_ - unclassified_);
}

double Evaluation::root_mean_squared_error() const {
  return std::sqrt(sum_sqr_err_ / (with_class_ - unclassified_));
}

std::string Evaluation::summary_text() const {
  std::string t;
  if (with_class_ > 0) {
    if (nominal_) {
      t += "Correctly Classified Instances     " + weka_double_to_string(correct_, 12, 4) +
           "     " + weka_double_to_string(pct_correct(), 12, 4) + " %\n";
      t += "Incorrectly Classified Instances   " + weka_double_to_string(incorrect_, 12, 4) +
           "     " + weka_double_to_string(100 * incorrect_ / with_class_, 12, 4) + " %\n";
      t += "Kappa statistic                    " + weka_double_to_string(kappa(), 12, 4) + "\n";
    } else {
      t += "Correlation coefficient            " + weka_double_to_string(correlation(), 12, 4) +
           "\n";
    }
    const double mae = mean_absolute_error();
    const double rmse = root_mean_squared_error();
    const double prior_mae = sum_prior_abs_err_ / with_class_;
    const double prior_rmse = std::sqrt(sum_prior_sqr_err_ / with_class_);
    t += "Mean absolute error                " + weka_double_to_string(mae, 12, 4) + "\n";
    t += "Root mean squared error            " + weka_double_to_string(rmse, 12, 4) + "\n";
    t += "Relative absolute error            " +
         weka_double_to_string(100 * mae / prior_mae, 12, 4) + " %\n";
    t += "Root relative squared error        " +
         weka_double_to_string(100.0 * rmse / prior_rmse, 12, 4) + " %\n";
  }
  if (internal::gr(unclassified_, 0)) {
    t += "UnClassified Instances             " + weka_double_to_string(unclassified_, 12, 4) +
         "     " + weka_double_to_string(100 * unclassified_ / with_class_, 12, 4) + " %\n";
  }
  t += "Total Number of Instances          " + weka_double_to_string(with_class_, 12, 4) + "\n";
  return t;
}

namespace {

std::string short_id(int num, int width) {
  static const char kIds[] = "abcdefghijklmnopqrstuvwxyz";
  std::string id(static_cast<std::size_t>(std::max(width, 0)), ' ');
  int i;
  for (i = width - 1; i >= 0; --i) {
    id[i] = kIds[num % 26];
    num = num / 26 - 1;
    if (num < 0) break;
  }
  for (--i; i >= 0; --i) id[i] = ' ';
  return id;
}

}  // namespace

std::string Evaluation::confusion_text() const {
  if (!nominal_) return "";
  double max_value = 0;
  bool fractional = false;
  for (int i = 0; i < classes_; ++i) {
    for (int j = 0; j < classes_; ++j) {
      double current = confusion_[i][j];
      if (current < 0) current *= -10;
      if (current > max_value) max_value = current;
      const double fract = current - std::rint(current);
      if (!fractional && (std::log(fract) / std::log(10)) >= -2) fractional = true;
    }
  }
  const int width =
      1 + std::max(static_cast<int>(std::log(max_value) / std::log(10) + (fractional ? 3 : 0)),
                   static_cast<int>(std::log(classes_) / std::log(26)));
  std::string t = "=== Confusion Matrix ===\n\n";
  for (int i = 0; i < classes_; ++i) {
    t += ' ';
    t += fractional ? short_id(i, width - 3) + "   " : short_id(i, width);
  }
  t += "   <-- classified as\n";
  for (int i = 0; i < classes_; ++i) {
    for (int j = 0; j < classes_; ++j) {
      t += ' ';
      t += weka_double_to_string(confusion_[i][j], width, fractional ? 2 : 0);
    }
    t += " | ";
    t += short_id(i, width);
    t += " = ";
    t += header_.class_attribute().values[i];
    t += '\n';
  }
  return t;
}

Evaluation cross_validate(const Trainer& trainer, const Dataset& input, int folds,
                          std::int64_t seed) {
  const Dataset data = input;
  std::vector<std::uint32_t> rows(data.num_rows());
  for (std::size_t r = 0; r < rows.size(); ++r) rows[r] = static_cast<std::uint32_t>(r);
  if (folds < 2) throw std::invalid_argument("cross-validation needs at least 2 folds");
  if (static_cast<std::size_t>(folds) > rows.size()) {
    throw std::invalid_argument("cross-validation: more folds than instances");
  }
  internal::JavaRandom random(seed);
  internal::weka_randomize(rows, random);
  if (data.class_attribute().is_nominal()) {
    std::vector<int> klass(data.num_rows());
    for (std::size_t r = 0; r < data.num_rows(); ++r) {
      klass[r] = is_missing(data.class_value(r)) ? -1 : static_cast<int>(data.class_value(r));
    }
    internal::weka_stratify(rows, klass, folds);
  }
  Evaluation evaluation(data.header());
  for (int fold = 0; fold < folds; ++fold) {
    std::vector<std::uint32_t> train_rows = internal::weka_train_fold(rows, folds, fold);
    internal::weka_randomize(train_rows, random);
    const std::vector<std::uint32_t> test_rows = internal::weka_test_fold(rows, folds, fold);
    const Dataset train =
        data.subset(std::vector<std::size_t>(train_rows.begin(), train_rows.end()));
    const Dataset test = data.subset(std::vector<std::size_t>(test_rows.begin(), test_rows.end()));
    set_priors(evaluation, train);
    const std::unique_ptr<Classifier> model = trainer(train);
    evaluation.evaluate(*model, test);
  }
  return evaluation;
}

}  // namespace autoexp::learners
