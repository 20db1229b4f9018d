// Parameter values as the experience models see them: a task's active parameters (name →
// recorder::Value) turned into features — numbers stay numbers, texts and bools become
// labels, a pose becomes NAME.x, NAME.y, NAME.z (metres) and NAME.yaw (radians).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/dataset.h"
#include "recorder/query.h"
#include "recorder/value.h"

namespace autoexp::learners {

/// Parameters given by a plan (its active RTPs and the values it considers), by name.
using ParameterValues = std::map<std::string, recorder::Value>;

/// A feature value: missing, a number or a label (learners/dataset.h Cell).
using Feature = Cell;

/// Features by name.
using FeatureRow = std::map<std::string, Feature>;

/// The features of parameter values (see the file comment).
FeatureRow features_of(const ParameterValues& values);

/// The features of a task instance's active parameters (recorder::active_parameters:
/// its own first, then inherited ones not shadowed).
FeatureRow features_of(const recorder::TaskInstance& instance);

/// A feature as JSON: null, a number or a string.
nlohmann::json feature_json(const Feature& feature);
/// Inverse of feature_json (throws std::invalid_argument naming `path` for other JSON).
Feature feature_from_json(const nlohmann::json& j, const std::string& path);

/// A Dataset over feature rows plus a class column: every feature name becomes an attribute
/// (sorted by name; numeric if all its present values are numbers, else nominal with the
/// numbers written as text), `class_name` last with `class_values` (labels, or numbers when
/// `numeric_class`). A feature named like the class is renamed "param:NAME".
Dataset feature_dataset(const std::string& relation, const std::vector<FeatureRow>& rows,
                        const std::string& class_name, const std::vector<Feature>& class_values);

/// The value vector of `features` in `header`'s attribute order (class missing), for
/// Classifier::distribution: absent features and labels unknown to the header are missing.
std::vector<double> header_values(const Header& header, const FeatureRow& features);

}  // namespace autoexp::learners
