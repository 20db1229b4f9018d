// OMPL state samplers driven by autoexp's seeded Rng (learners/random.h) instead of OMPL's
// global generator, so that a query's seed alone decides its samples, whatever ran before.
#pragma once

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

#include <cstdint>

#include "learners/random.h"

namespace autoexp::planner::internal {

/// Uniform / near / Gaussian sampling for RealVectorStateSpace and SE2StateSpace.
class SeededSampler : public ompl::base::StateSampler {
 public:
  SeededSampler(const ompl::base::StateSpace* space, std::uint64_t seed);
  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                         double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                      double std_dev) override;

 private:
  bool se2_;
  Rng rng_;
};

/// A StateSamplerAllocator for `space` seeded with `seed` (each allocation gets a sub-stream).
ompl::base::StateSamplerAllocator seeded_sampler_allocator(std::uint64_t seed);

}  // namespace autoexp::planner::internal
