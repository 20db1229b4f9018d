// Weka's seeded reordering of instances, reproduced exactly: java.util.Random (the 48-bit
// LCG of its specification), Instances.randomize, Instances.stratify, trainCV and testCV.
// With these, a cross-validation or a REPTree pruning split picks the same rows as Weka.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace autoexp::learners::internal {

/// java.util.Random: same seed, same sequence as Java.
class JavaRandom {
 public:
  explicit JavaRandom(std::int64_t seed) { set_seed(seed); }
  void set_seed(std::int64_t seed) {
    seed_ = (static_cast<std::uint64_t>(seed) ^ 0x5DEECE66DULL) & ((1ULL << 48) - 1);
  }
  /// Random.next(bits).
  std::int32_t next(int bits);
  /// Random.nextInt(bound), bound > 0.
  std::int32_t next_int(std::int32_t bound);
  /// Random.nextDouble().
  double next_double();

 private:
  std::uint64_t seed_ = 0;
};

/// Instances.randomize: Fisher–Yates from the end with nextInt(j + 1).
template <typename T>
void weka_randomize(std::vector<T>& items, JavaRandom& random) {
  for (std::size_t j = items.size(); j-- > 1;) {
    std::swap(items[j],
              items[static_cast<std::size_t>(random.next_int(static_cast<std::int32_t>(j + 1)))]);
  }
}

/// Instances.stratify for a nominal class: groups rows by class in Weka's peculiar order,
/// then interleaves them so each fold gets its share. `klass[row]` is the class (-1 missing).
void weka_stratify(std::vector<std::uint32_t>& rows, const std::vector<int>& klass, int folds);

/// Instances.trainCV(folds, fold) (without the randomize that Weka's 3-argument form adds).
std::vector<std::uint32_t> weka_train_fold(const std::vector<std::uint32_t>& rows, int folds,
                                           int fold);

/// Instances.testCV(folds, fold).
std::vector<std::uint32_t> weka_test_fold(const std::vector<std::uint32_t>& rows, int folds,
                                          int fold);

}  // namespace autoexp::learners::internal
