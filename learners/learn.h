// `autoexp learn`: one model version built from an archive — residence priors, expectation
// models (generalized task tree, J48 per task type for the outcome, REPTree for the duration),
// MMVG costmaps of successful grasp base poses, learned failure strategies, the prototypical
// experience with its ranked paths — and its
// manifest.json, written last. The same archive and options give byte-identical files.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "learners/base_pose_costmaps.h"
#include "learners/expectation_training.h"
#include "learners/experience_source.h"
#include "learners/residence_priors.h"

namespace autoexp::learners {

/// What to learn from and where to write.
struct LearnOptions {
  std::string archive;  ///< campaign archive or episode.db (read only)
  std::string out;      ///< model-version directory (created; an old manifest is removed first)
  ExperienceSelection selection;
  ExpectationTrainingOptions expectation;
  ResidenceOptions residence;
  CostmapOptions costmaps;
};

/// Builds the model version; returns its manifest (as written). Throws ExperienceError for a
/// bad archive or selection and ModelFileError when the directory cannot be written; then
/// no manifest.json exists in `out`.
nlohmann::json learn_models(const LearnOptions& options);

/// The one-paragraph report `autoexp learn` prints about a manifest.
std::string learn_report(const nlohmann::json& manifest, const std::string& out);

}  // namespace autoexp::learners
