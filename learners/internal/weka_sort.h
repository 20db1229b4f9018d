// Weka's index sort (weka.core.Utils.sort for doubles): median-of-three quicksort, not
// stable, missing values last. REPTree sorts its numeric attributes with it once, and the
// resulting order decides its floating-point sums; reproducing it keeps trees identical.
#pragma once

#include <vector>

namespace autoexp::learners::internal {

/// Positions of `values` in ascending order as Weka's Utils.sort returns them (NaN is
/// treated as the largest double).
std::vector<int> weka_sort_indices(std::vector<double> values);

}  // namespace autoexp::learners::internal
