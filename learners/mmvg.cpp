// MMVG fitting (clusters → Gaussians → mixture), evaluation, sampling and JSON.
#include "learners/mmvg.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "learners/internal/json_fields.h"

namespace autoexp::learners {

namespace {

constexpr double kLog2Pi = 1.8378770664093454836;  // log(2π)

bool is_angle(const MmvgDimension& d, const MmvgOptions& o) {
  return d.kind == MmvgDimension::Kind::kAngle && !o.original_tool;
}

void finish_gaussian(MmvgGaussian& g) {
  const Eigen::Index d = g.mean.size();
  const Eigen::LLT<Eigen::MatrixXd> llt(g.covariance);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("MMVG: a covariance matrix is not positive definite");
  }
  g.inverse = llt.solve(Eigen::MatrixXd::Identity(d, d));
  const double log_det = 2 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  g.log_normaliser = -0.5 * (static_cast<double>(d) * kLog2Pi + log_det);
}

// Mean and (maximum-likelihood) covariance of the members, plus the ridge.
MmvgGaussian make_gaussian(const PointMatrix& points, const std::vector<int>& members,
                           double ridge) {
  const Eigen::Index d = points.cols();
  MmvgGaussian g;
  g.size = static_cast<int>(members.size());
  g.mean = Eigen::VectorXd::Zero(d);
  for (int i : members) g.mean += points.row(i).transpose();
  g.mean /= static_cast<double>(members.size());
  g.covariance = Eigen::MatrixXd::Zero(d, d);
  for (int i : members) {
    const Eigen::VectorXd diff = points.row(i).transpose() - g.mean;
    g.covariance += diff * diff.transpose();
  }
  g.covariance /= static_cast<double>(members.size());
  g.covariance.diagonal().array() += ridge;
  finish_gaussian(g);
  return g;
}

double mahalanobis2(const MmvgGaussian& g, const Eigen::VectorXd& f) {
  const Eigen::VectorXd diff = f - g.mean;
  return diff.dot(g.inverse * diff);
}

}  // namespace

int Mmvg::feature_count() const {
  int n = 0;
  for (const auto& d : dimensions_) {
    if (d.kind == MmvgDimension::Kind::kNominal) continue;
    n += is_angle(d, options_) ? 2 : 1;
  }
  return n;
}

Eigen::VectorXd Mmvg::features(std::span<const double> values) const {
  if (values.size() != dimensions_.size()) {
    throw std::invalid_argument(
        fmt::format("MMVG: expected {} values, got {}", dimensions_.size(), values.size()));
  }
  Eigen::VectorXd f(feature_count());
  int j = 0;
  for (std::size_t i = 0; i < dimensions_.size(); ++i) {
    const MmvgDimension& d = dimensions_[i];
    if (d.kind == MmvgDimension::Kind::kNominal) continue;
    if (is_angle(d, options_)) {
      const double radians = d.degrees ? values[i] * M_PI / 180.0 : values[i];
      f[j++] = std::cos(radians);
      f[j++] = std::sin(radians);
    } else {
      f[j++] = values[i];
    }
  }
  return f;
}

namespace {

std::vector<int> nominal_labels(const std::vector<MmvgDimension>& dims,
                                std::span<const double> values) {
  std::vector<int> labels;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (dims[i].kind == MmvgDimension::Kind::kNominal) {
      labels.push_back(static_cast<int>(std::lround(values[i])));
    }
  }
  return labels;
}

}  // namespace

Mmvg Mmvg::fit(const std::vector<std::vector<double>>& rows, std::vector<MmvgDimension> dimensions,
               const MmvgOptions& options) {
  if (dimensions.empty()) throw std::invalid_argument("MMVG: no dimensions");
  if (options.kmax < 1) throw std::invalid_argument("MMVG: kmax must be at least 1");
  Mmvg model;
  model.dimensions_ = std::move(dimensions);
  model.options_ = options;
  if (model.feature_count() == 0) {
    throw std::invalid_argument("MMVG: needs at least one linear or angle dimension");
  }

  // Group complete rows by their nominal labels (ordered, so the result is deterministic).
  std::map<std::vector<int>, std::vector<std::size_t>> groups;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != model.dimensions_.size()) {
      throw std::invalid_argument(fmt::format("MMVG: row {} has {} values, expected {}", r,
                                              rows[r].size(), model.dimensions_.size()));
    }
    bool complete = true;
    for (double v : rows[r]) complete = complete && std::isfinite(v);
    if (complete) groups[nominal_labels(model.dimensions_, rows[r])].push_back(r);
  }
  if (groups.empty()) throw std::invalid_argument("MMVG: no complete rows to fit");

  const SilhouetteMode mode =
      options.original_tool ? SilhouetteMode::kOriginalTool : SilhouetteMode::kCorrect;
  for (const auto& [labels, members] : groups) {
    PointMatrix points(static_cast<Eigen::Index>(members.size()), model.feature_count());
    for (std::size_t i = 0; i < members.size(); ++i) {
      points.row(static_cast<Eigen::Index>(i)) = model.features(rows[members[i]]).transpose();
    }
    // Ridge scale: the mean per-feature variance of this group.
    const Eigen::RowVectorXd centre = points.colwise().mean();
    const double mean_variance = (points.rowwise() - centre).array().square().sum() /
                                 static_cast<double>(points.rows() * points.cols());
    const double ridge = std::max(options.ridge * mean_variance, 1e-9);

    // K-means for k = 1..kmax; the best silhouette (smallest k among equals) wins.
    MmvgMixture mixture;
    mixture.labels = labels;
    mixture.points = members.size();
    const int kmax = std::min<int>(options.kmax, static_cast<int>(members.size()));
    KMeansResult best;
    double best_silhouette = -std::numeric_limits<double>::infinity();
    for (int k = 1; k <= kmax; ++k) {
      KMeansResult r;
      if (options.original_tool) {
        r = kmeans_original_tool(points, k, options.seed);
      } else {
        KMeansOptions ko;
        ko.k = k;
        ko.seed = options.seed;
        ko.restarts = options.restarts;
        r = kmeans(points, ko);
      }
      // The original tool's k = 1 scores below any k > 1 (it compared against "no cluster").
      const double s = options.original_tool && k == 1
                           ? -1.0
                           : mean_silhouette(points, r.assignment, k, mode,
                                             options.silhouette_sample, options.seed);
      mixture.silhouettes.push_back(s);
      if (s > best_silhouette) {
        best_silhouette = s;
        best = std::move(r);
        mixture.k = k;
      }
    }

    // One Gaussian per (non-empty) cluster.
    std::vector<std::vector<int>> clusters(static_cast<std::size_t>(mixture.k));
    for (std::size_t i = 0; i < best.assignment.size(); ++i) {
      clusters[best.assignment[i]].push_back(static_cast<int>(i));
    }
    const std::size_t min_size =
        options.original_tool
            ? static_cast<std::size_t>(static_cast<double>(members.size()) / (2.5 * mixture.k))
            : 1;
    for (const auto& c : clusters) {
      if (c.empty() || c.size() < min_size) continue;  // the original tool's outlier rule
      mixture.gaussians.push_back(make_gaussian(points, c, ridge));
    }
    if (mixture.gaussians.empty()) {
      throw std::invalid_argument("MMVG: every cluster was dropped as an outlier");
    }
    std::size_t kept = 0;
    for (const auto& g : mixture.gaussians) kept += static_cast<std::size_t>(g.size);
    for (auto& g : mixture.gaussians) {
      g.weight = options.weights_by_size && !options.original_tool
                     ? static_cast<double>(g.size) / static_cast<double>(kept)
                     : 1.0 / static_cast<double>(mixture.gaussians.size());
    }
    model.by_labels_[labels] = model.mixtures_.size();
    model.mixtures_.push_back(std::move(mixture));
  }
  return model;
}

const MmvgMixture* Mmvg::mixture_for(std::span<const double> values) const {
  const auto it = by_labels_.find(nominal_labels(dimensions_, values));
  return it == by_labels_.end() ? nullptr : &mixtures_[it->second];
}

double Mmvg::density(std::span<const double> values) const {
  const MmvgMixture* m = mixture_for(values);
  if (m == nullptr) return 0;
  const Eigen::VectorXd f = features(values);
  double sum = 0;
  for (const auto& g : m->gaussians) {
    sum += g.weight * std::exp(g.log_normaliser - 0.5 * mahalanobis2(g, f));
  }
  return sum;
}

double Mmvg::unnormalised(std::span<const double> values) const {
  const MmvgMixture* m = mixture_for(values);
  if (m == nullptr) return 0;
  const Eigen::VectorXd f = features(values);
  double sum = 0;
  for (const auto& g : m->gaussians) sum += g.weight * std::exp(-0.5 * mahalanobis2(g, f));
  return sum;
}

std::vector<double> Mmvg::sample(Rng& rng, const std::vector<int>& labels) const {
  const auto it = by_labels_.find(labels);
  if (it == by_labels_.end()) {
    throw std::invalid_argument("MMVG: no mixture for the given nominal labels");
  }
  const MmvgMixture& m = mixtures_[it->second];
  // Pick a Gaussian by weight, then draw from it through its Cholesky factor.
  double u = rng.uniform01();
  std::size_t pick = m.gaussians.size() - 1;
  for (std::size_t i = 0; i < m.gaussians.size(); ++i) {
    u -= m.gaussians[i].weight;
    if (u < 0) {
      pick = i;
      break;
    }
  }
  const MmvgGaussian& g = m.gaussians[pick];
  Eigen::VectorXd z(g.mean.size());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = rng.normal();
  const Eigen::VectorXd f = g.mean + Eigen::LLT<Eigen::MatrixXd>(g.covariance).matrixL() * z;
  // Back to the columns' units.
  std::vector<double> out(dimensions_.size());
  int j = 0;
  std::size_t label = 0;
  for (std::size_t i = 0; i < dimensions_.size(); ++i) {
    const MmvgDimension& d = dimensions_[i];
    if (d.kind == MmvgDimension::Kind::kNominal) {
      out[i] = labels[label++];
    } else if (is_angle(d, options_)) {
      const double radians = std::atan2(f[j + 1], f[j]);
      out[i] = d.degrees ? radians * 180.0 / M_PI : radians;
      j += 2;
    } else {
      out[i] = f[j++];
    }
  }
  return out;
}

namespace {

const char* kind_name(MmvgDimension::Kind k) {
  switch (k) {
    case MmvgDimension::Kind::kLinear:
      return "linear";
    case MmvgDimension::Kind::kAngle:
      return "angle";
    case MmvgDimension::Kind::kNominal:
      return "nominal";
  }
  return "linear";
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

Eigen::MatrixXd matrix_from(const nlohmann::json& j, Eigen::Index n, const std::string& path) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n) {
    throw std::invalid_argument(fmt::format("field '{}': expected {} rows", path, n));
  }
  Eigen::MatrixXd m(n, n);
  for (Eigen::Index r = 0; r < n; ++r) {
    if (!j[r].is_array() || static_cast<Eigen::Index>(j[r].size()) != n) {
      throw std::invalid_argument(fmt::format("field '{}[{}]': expected {} numbers", path, r, n));
    }
    for (Eigen::Index c = 0; c < n; ++c) {
      m(r, c) = internal::number_value(j[r][c], fmt::format("{}[{}][{}]", path, r, c));
    }
  }
  return m;
}

}  // namespace

nlohmann::json Mmvg::to_json() const {
  nlohmann::json dims = nlohmann::json::array();
  for (const auto& d : dimensions_) {
    nlohmann::json e{{"name", d.name}, {"kind", kind_name(d.kind)}};
    if (d.kind == MmvgDimension::Kind::kAngle) e["degrees"] = d.degrees;
    if (d.kind == MmvgDimension::Kind::kNominal) e["labels"] = d.labels;
    dims.push_back(e);
  }
  nlohmann::json mixtures = nlohmann::json::array();
  for (const auto& m : mixtures_) {
    nlohmann::json gaussians = nlohmann::json::array();
    for (const auto& g : m.gaussians) {
      gaussians.push_back(
          {{"weight", g.weight},
           {"size", g.size},
           {"mean", std::vector<double>(g.mean.data(), g.mean.data() + g.mean.size())},
           {"covariance", matrix_json(g.covariance)}});
    }
    mixtures.push_back({{"labels", m.labels},
                        {"points", m.points},
                        {"k", m.k},
                        {"silhouettes", m.silhouettes},
                        {"gaussians", gaussians}});
  }
  return {{"dimensions", dims},
          {"options",
           {{"kmax", options_.kmax},
            {"seed", options_.seed},
            {"restarts", options_.restarts},
            {"weights_by_size", options_.weights_by_size},
            {"ridge", options_.ridge},
            {"silhouette_sample", options_.silhouette_sample},
            {"original_tool", options_.original_tool}}},
          {"mixtures", mixtures}};
}

Mmvg Mmvg::from_json(const nlohmann::json& j) {
  using internal::array_field;
  using internal::field;
  Mmvg model;
  const auto& dims = array_field(j, "dimensions", "model");
  for (std::size_t i = 0; i < dims.size(); ++i) {
    const std::string p = fmt::format("model.dimensions[{}]", i);
    MmvgDimension d;
    d.name = internal::string_field(dims[i], "name", p);
    const std::string kind = internal::string_field(dims[i], "kind", p);
    if (kind == "linear") {
      d.kind = MmvgDimension::Kind::kLinear;
    } else if (kind == "angle") {
      d.kind = MmvgDimension::Kind::kAngle;
      d.degrees = internal::bool_field(dims[i], "degrees", p);
    } else if (kind == "nominal") {
      d.kind = MmvgDimension::Kind::kNominal;
      for (const auto& l : array_field(dims[i], "labels", p)) {
        if (!l.is_string()) throw std::invalid_argument("field '" + p + ".labels': strings");
        d.labels.push_back(l.get<std::string>());
      }
    } else {
      throw std::invalid_argument("field '" + p + ".kind': expected linear, angle or nominal");
    }
    model.dimensions_.push_back(d);
  }
  const auto& o = field(j, "options", "model");
  model.options_.kmax = static_cast<int>(internal::integer_field(o, "kmax", "model.options"));
  model.options_.seed =
      static_cast<std::uint64_t>(internal::integer_field(o, "seed", "model.options"));
  model.options_.restarts =
      static_cast<int>(internal::integer_field(o, "restarts", "model.options"));
  model.options_.weights_by_size = internal::bool_field(o, "weights_by_size", "model.options");
  model.options_.ridge = internal::number_field(o, "ridge", "model.options");
  model.options_.silhouette_sample =
      static_cast<std::size_t>(internal::integer_field(o, "silhouette_sample", "model.options"));
  model.options_.original_tool = internal::bool_field(o, "original_tool", "model.options");
  const Eigen::Index d = model.feature_count();
  std::size_t nominal = 0;
  for (const auto& dim : model.dimensions_) nominal += dim.kind == MmvgDimension::Kind::kNominal;

  const auto& mixtures = array_field(j, "mixtures", "model");
  for (std::size_t i = 0; i < mixtures.size(); ++i) {
    const std::string p = fmt::format("model.mixtures[{}]", i);
    MmvgMixture m;
    for (const auto& l : array_field(mixtures[i], "labels", p)) {
      if (!l.is_number_integer()) throw std::invalid_argument("field '" + p + ".labels': integers");
      m.labels.push_back(l.get<int>());
    }
    if (m.labels.size() != nominal) {
      throw std::invalid_argument("field '" + p + ".labels': one per nominal dimension");
    }
    m.points = static_cast<std::size_t>(internal::integer_field(mixtures[i], "points", p));
    m.k = static_cast<int>(internal::integer_field(mixtures[i], "k", p));
    for (const auto& s : array_field(mixtures[i], "silhouettes", p)) {
      m.silhouettes.push_back(internal::number_value(s, p + ".silhouettes"));
    }
    const auto& gaussians = array_field(mixtures[i], "gaussians", p);
    if (gaussians.empty()) throw std::invalid_argument("field '" + p + ".gaussians': empty");
    for (std::size_t gi = 0; gi < gaussians.size(); ++gi) {
      const std::string gp = fmt::format("{}.gaussians[{}]", p, gi);
      MmvgGaussian g;
      g.weight = internal::number_field(gaussians[gi], "weight", gp);
      g.size = static_cast<int>(internal::integer_field(gaussians[gi], "size", gp));
      const auto& mean = array_field(gaussians[gi], "mean", gp);
      if (static_cast<Eigen::Index>(mean.size()) != d) {
        throw std::invalid_argument(fmt::format("field '{}.mean': expected {} numbers", gp, d));
      }
      g.mean.resize(d);
      for (Eigen::Index x = 0; x < d; ++x)
        g.mean[x] = internal::number_value(mean[x], gp + ".mean");
      g.covariance = matrix_from(field(gaussians[gi], "covariance", gp), d, gp + ".covariance");
      try {
        finish_gaussian(g);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(fmt::format("field '{}': {}", gp, e.what()));
      }
      m.gaussians.push_back(std::move(g));
    }
    if (model.by_labels_.count(m.labels)) {
      throw std::invalid_argument("field '" + p + ".labels': labels repeated");
    }
    model.by_labels_[m.labels] = model.mixtures_.size();
    model.mixtures_.push_back(std::move(m));
  }
  return model;
}

}  // namespace autoexp::learners
