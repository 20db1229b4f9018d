// Mixed Multivariate Gaussian distributions (MMVG, thesis 5.6): K-means for k = 1..kmax,
// k chosen by the best mean silhouette, one Gaussian per cluster (mean and covariance with a
// small ridge), mixed with equal weights (thesis) or by cluster size. Nominal dimensions are
// exact indices: they select the mixture fitted on the rows with those labels and are never
// interpolated. Angles enter as (cos θ, sin θ), not as degrees next to metres.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "learners/kmeans.h"
#include "learners/random.h"

namespace autoexp::learners {

/// One column of the data as the MMVG sees it.
struct MmvgDimension {
  enum class Kind {
    kLinear,   ///< a real value used as is (metres, seconds, …)
    kAngle,    ///< an angle, modelled as (cos θ, sin θ)
    kNominal,  ///< a label index: selects the mixture, never interpolated
  };
  std::string name;
  Kind kind = Kind::kLinear;
  bool degrees = false;             ///< kAngle: the column is in degrees (else radians)
  std::vector<std::string> labels;  ///< kNominal: the label of each index (for printing)

  static MmvgDimension linear(std::string name) {
    return {std::move(name), Kind::kLinear, false, {}};
  }
  static MmvgDimension angle(std::string name, bool degrees) {
    return {std::move(name), Kind::kAngle, degrees, {}};
  }
  static MmvgDimension nominal(std::string name, std::vector<std::string> labels) {
    return {std::move(name), Kind::kNominal, false, std::move(labels)};
  }
};

/// Fitting options.
struct MmvgOptions {
  int kmax = 10;                 ///< largest k tried (k = 1..kmax, at most the point count)
  std::uint64_t seed = 1;        ///< K-means and silhouette-sample seed
  int restarts = 3;              ///< K-means restarts per k
  bool weights_by_size = false;  ///< weight Gaussians by cluster size instead of 1/m
  /// Ridge added to each covariance's diagonal, as a fraction of the mean per-feature
  /// variance of the data (at least 1e-9), so single-point or flat clusters stay finite.
  double ridge = 1e-3;
  /// Silhouettes on a seeded sample of this many points when there are more (0 = all).
  std::size_t silhouette_sample = 2000;
  /// Compatibility with the thesis's original tool (MultiVarGauss): angles are raw linear
  /// numbers (degrees next to metres), K-means starts from the first k points, the silhouette
  /// counts each point in its own cluster, and after choosing k, clusters smaller than
  /// n / (2.5 k) are dropped as outliers. Weights stay equal.
  bool original_tool = false;
};

/// One Gaussian of a mixture, in feature space.
struct MmvgGaussian {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  Eigen::MatrixXd inverse;
  double log_normaliser = 0;  ///< −½ (d log 2π + log det Σ)
  double weight = 0;
  int size = 0;  ///< training points in the cluster
};

/// The mixture for one combination of nominal labels.
struct MmvgMixture {
  std::vector<int> labels;  ///< label index per nominal dimension
  std::vector<MmvgGaussian> gaussians;
  std::size_t points = 0;
  int k = 0;
  std::vector<double> silhouettes;  ///< mean silhouette for k = 1..(tried)
};

/// A fitted MMVG over the given dimensions.
class Mmvg {
 public:
  /// Fits on rows of values in dimension order (angles in the stated unit, nominal values as
  /// label indices; NaN rows are skipped). Throws std::invalid_argument on bad shapes or
  /// when no row remains.
  static Mmvg fit(const std::vector<std::vector<double>>& rows,
                  std::vector<MmvgDimension> dimensions, const MmvgOptions& options = {});

  const std::vector<MmvgDimension>& dimensions() const { return dimensions_; }
  const MmvgOptions& options() const { return options_; }
  const std::vector<MmvgMixture>& mixtures() const { return mixtures_; }
  /// The mixture for the nominal labels of `values` (nullptr if those labels were unseen).
  const MmvgMixture* mixture_for(std::span<const double> values) const;
  /// Number of features (columns of the Gaussians).
  int feature_count() const;
  /// The feature vector of a row (angles → cos, sin; nominal dimensions dropped).
  Eigen::VectorXd features(std::span<const double> values) const;

  /// The normalised mixture density Σ w_i N(f; μ_i, Σ_i) at `values` (0 for unseen labels).
  double density(std::span<const double> values) const;
  /// The thesis's unnormalised form Σ w_i exp(−½ (f − μ_i)ᵀ Σ_i⁻¹ (f − μ_i)) (Eq. 5.2/5.3,
  /// with the inverse that Eq. 5.2 as printed omits); at most 1.
  double unnormalised(std::span<const double> values) const;
  /// Draws one row from the mixture for the given nominal labels (one index per nominal
  /// dimension, in order); angles come back in their unit, in (−π, π] or (−180, 180].
  /// Throws std::invalid_argument if there is no mixture for those labels.
  std::vector<double> sample(Rng& rng, const std::vector<int>& labels = {}) const;

  /// Versioned-model payload and back (from_json throws std::invalid_argument).
  nlohmann::json to_json() const;
  static Mmvg from_json(const nlohmann::json& json);

 private:
  std::vector<MmvgDimension> dimensions_;
  MmvgOptions options_;
  std::vector<MmvgMixture> mixtures_;
  std::map<std::vector<int>, std::size_t> by_labels_;
};

}  // namespace autoexp::learners
