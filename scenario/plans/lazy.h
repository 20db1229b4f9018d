// Lazy solution sequences (thesis 4.3.6, 6.1.3 lazy-mapcar over Prolog solutions): a
// sequence computes its next solution only when asked (has_solutions / next_solution), so
// that expensive candidates (grasps over handles x arms, base poses, placements) are never
// computed beyond the one that works. Sequences concatenate in priority order and filter.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

namespace autoexp::scenario::plans {

/// A lazily computed sequence of solutions of type T. Copies share their position.
template <typename T>
class Lazy {
 public:
  /// Returns the next solution, or nullopt when there are no more (then never called again).
  using Generator = std::function<std::optional<T>()>;

  Lazy() : Lazy(Generator([] { return std::optional<T>(); })) {}
  explicit Lazy(Generator next) : state_(std::make_shared<State>()) {
    state_->next = std::move(next);
  }

  /// The solutions of a vector, in order.
  static Lazy from(std::vector<T> items) {
    auto data = std::make_shared<std::vector<T>>(std::move(items));
    auto index = std::make_shared<std::size_t>(0);
    return Lazy(Generator([data, index]() -> std::optional<T> {
      if (*index >= data->size()) return std::nullopt;
      return (*data)[(*index)++];
    }));
  }

  /// True when another solution exists (computes it, once).
  bool has_solutions() {
    State& s = *state_;
    if (!s.buffer && !s.exhausted) {
      s.buffer = s.next();
      if (!s.buffer) {
        s.exhausted = true;
        s.next = nullptr;
      }
    }
    return s.buffer.has_value();
  }

  /// The next solution; throws std::out_of_range when there is none.
  T next_solution() {
    if (!has_solutions()) throw std::out_of_range("lazy sequence: no more solutions");
    T out = std::move(*state_->buffer);
    state_->buffer.reset();
    ++state_->produced;
    return out;
  }

  /// Number of solutions taken so far.
  int produced() const { return state_->produced; }

  /// This sequence's solutions, then `more`'s.
  Lazy then(Lazy more) const {
    Lazy first = *this;
    return Lazy(Generator([first, more]() mutable -> std::optional<T> {
      if (first.has_solutions()) return first.next_solution();
      if (more.has_solutions()) return more.next_solution();
      return std::nullopt;
    }));
  }

  /// The solutions for which `keep` is true.
  Lazy filter(std::function<bool(const T&)> keep) const {
    Lazy source = *this;
    return Lazy(Generator([source, keep]() mutable -> std::optional<T> {
      while (source.has_solutions()) {
        T t = source.next_solution();
        if (keep(t)) return t;
      }
      return std::nullopt;
    }));
  }

  /// At most `n` solutions.
  Lazy take(int n) const {
    Lazy source = *this;
    auto left = std::make_shared<int>(n);
    return Lazy(Generator([source, left]() mutable -> std::optional<T> {
      if (*left <= 0 || !source.has_solutions()) return std::nullopt;
      --*left;
      return source.next_solution();
    }));
  }

 private:
  struct State {
    Generator next;
    std::optional<T> buffer;
    bool exhausted = false;
    int produced = 0;
  };
  std::shared_ptr<State> state_;
};

}  // namespace autoexp::scenario::plans
