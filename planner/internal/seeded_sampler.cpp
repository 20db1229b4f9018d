// Seeded OMPL samplers for joint spaces and SE(2).
#include "planner/internal/seeded_sampler.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace autoexp::planner::internal {
namespace ob = ompl::base;

SeededSampler::SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
    : ob::StateSampler(space), se2_(space->getType() == ob::STATE_SPACE_SE2), rng_(seed) {}

void SeededSampler::sampleUniform(ob::State* state) {
  if (se2_) {
    const auto* space = space_->as<ob::SE2StateSpace>();
    const ob::RealVectorBounds& b = space->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setX(rng_.uniform(b.low[0], b.high[0]));
    s->setY(rng_.uniform(b.low[1], b.high[1]));
    s->setYaw(rng_.uniform(-M_PI, M_PI));
    return;
  }
  const auto* space = space_->as<ob::RealVectorStateSpace>();
  const ob::RealVectorBounds& b = space->getBounds();
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  for (unsigned i = 0; i < space->getDimension(); ++i)
    s->values[i] = rng_.uniform(b.low[i], b.high[i]);
}

void SeededSampler::sampleUniformNear(ob::State* state, const ob::State* near, double distance) {
  if (se2_) {
    const auto* space = space_->as<ob::SE2StateSpace>();
    const ob::RealVectorBounds& b = space->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    s->setX(
        std::clamp(rng_.uniform(n->getX() - distance, n->getX() + distance), b.low[0], b.high[0]));
    s->setY(
        std::clamp(rng_.uniform(n->getY() - distance, n->getY() + distance), b.low[1], b.high[1]));
    s->setYaw(n->getYaw() + rng_.uniform(-distance, distance));
    space_->enforceBounds(state);
    return;
  }
  const auto* space = space_->as<ob::RealVectorStateSpace>();
  const ob::RealVectorBounds& b = space->getBounds();
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  const auto* n = near->as<ob::RealVectorStateSpace::StateType>();
  for (unsigned i = 0; i < space->getDimension(); ++i)
    s->values[i] = std::clamp(rng_.uniform(n->values[i] - distance, n->values[i] + distance),
                              b.low[i], b.high[i]);
}

void SeededSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  if (se2_) {
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    const auto* n = mean->as<ob::SE2StateSpace::StateType>();
    s->setX(rng_.normal(n->getX(), std_dev));
    s->setY(rng_.normal(n->getY(), std_dev));
    s->setYaw(rng_.normal(n->getYaw(), std_dev));
    space_->enforceBounds(state);
    return;
  }
  const auto* space = space_->as<ob::RealVectorStateSpace>();
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  const auto* n = mean->as<ob::RealVectorStateSpace::StateType>();
  for (unsigned i = 0; i < space->getDimension(); ++i)
    s->values[i] = rng_.normal(n->values[i], std_dev);
  space_->enforceBounds(state);
}

ob::StateSamplerAllocator seeded_sampler_allocator(std::uint64_t seed) {
  auto counter = std::make_shared<std::uint64_t>(0);
  return [seed, counter](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    const std::uint64_t sub = stream_seed(seed, "sampler" + std::to_string((*counter)++));
    return std::make_shared<SeededSampler>(space, sub);
  };
}

}  // namespace autoexp::planner::internal
