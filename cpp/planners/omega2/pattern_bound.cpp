#include "pattern_bound.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>

#include "../../detail/pipelined.hpp"

namespace objsearch::omega2::detail {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

template <class Fill>
bool PatternBound::backwards(Fill&& fill, const Termination* stop, int threads) const {
  // Blocks of the last slot's digit (the largest stride): an entry reads
  // entries one block of some slot further, so its own block or the next.
  const std::size_t n = slots_.size(), top = n - 1;
  return objsearch::detail::fill_backwards(
      static_cast<std::size_t>(slots_[top].steps) + 1, stride_[top], threads, stop,
      [&](std::size_t lo, std::size_t hi) {
        // The digits of hi - 1, then counted down along the batch.
        int p[kMaxContainers + 1];
        std::size_t rest = hi - 1;
        for (std::size_t j = 0; j < n; ++j) {
          p[j] = static_cast<int>(rest % (slots_[j].steps + 1));
          rest /= slots_[j].steps + 1;
        }
        for (std::size_t idx = hi; idx-- > lo;) {
          fill(idx, static_cast<const int*>(p));
          for (std::size_t j = 0; j < n && p[j]-- == 0; ++j) p[j] = slots_[j].steps;
        }
      });
}

/// Each slot's next block at digits p (index idx): its cost past the travel
/// to it (its own cost, the rest of P's weight waiting for it, and
/// `table`'s entry one block further) into after[], its slot into steps[];
/// how many. build and build_outside read it once for every `from`.
inline int PatternBound::next_blocks(std::size_t idx, const int* p, const std::vector<double>& table, double* after,
                                     int* steps) const {
  const double u = unrevealed_[idx];
  int ns = 0;
  for (std::size_t j = 0; j < slots_.size(); ++j)
    if (p[j] < slots_[j].steps) {
      const Block& b = slots_[j].block[p[j]];
      after[ns] = b.internal + (u - b.gain) * b.time + table[j * states_ + idx + stride_[j]];
      steps[ns++] = static_cast<int>(j);
    }
  return ns;
}

void PatternBound::build(const Hierarchy& h, const std::vector<std::vector<std::vector<Block>>>& blocks,
                         std::size_t max_entries, const Termination* stop, std::uint32_t exclude,
                         std::size_t min_slots, int threads) {
  slots_.clear();
  stride_.clear();
  value_.clear();
  unrevealed_.clear();
  mask_ = 0;
  travel_ = h.travel;
  // Chain containers with one key-place, heaviest first, while the table
  // (positions x progress vectors) fits.
  std::vector<int> order;
  for (std::size_t c = 0; c < h.containers.size(); ++c)
    if (!h.containers[c].by_object && !h.containers[c].multi_keyplace() && !h.containers[c].objects.empty() &&
        !(exclude >> c & 1))
      order.push_back(static_cast<int>(c));
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return h.containers[a].weight > h.containers[b].weight; });
  std::size_t states = 1;
  for (int c : order) {
    const ContainerPlan& plan = h.containers[c];
    const std::vector<Block>& b = blocks[c][0];
    const std::size_t grown = states * (b.size() + 1);
    if (grown * (slots_.size() + 1) > max_entries) continue;
    states = grown;
    Slot s{c, plan.keyplace, static_cast<int>(b.size()), b, {}};
    // Plan index -> blocks done, a partial block counted as done.
    int end = 0;
    s.digit.assign(plan.objects.size() + 1, 0);
    for (int i = 0, k = 0; i <= static_cast<int>(plan.objects.size()); ++i) {
      while (k < s.steps && end < i) end += b[k++].steps;
      s.digit[i] = k;
    }
    slots_.push_back(std::move(s));
  }
  if (slots_.size() < std::max<std::size_t>(1, min_slots)) {
    slots_.clear();
    return;
  }
  states_ = states;
  const std::size_t n = slots_.size();
  stride_.assign(n, 1);
  for (std::size_t j = 1; j < n; ++j) stride_[j] = stride_[j - 1] * (slots_[j - 1].steps + 1);
  for (const Slot& s : slots_) mask_ |= std::uint32_t{1} << s.container;
  slot_at_.assign(h.num_keyplaces, -1);
  for (std::size_t j = 0; j < n; ++j) slot_at_[slots_[j].keyplace] = static_cast<int>(j);
  // P's weight left at each progress vector.
  unrevealed_.assign(states_, 0.0);
  std::vector<int> p(n, 0);
  for (std::size_t idx = 0; idx < states_; ++idx) {
    double left = 0;
    for (std::size_t j = 0; j < n; ++j)
      for (int i = p[j]; i < slots_[j].steps; ++i) left += slots_[j].block[i].gain;
    unrevealed_[idx] = left;
    for (std::size_t j = 0; j < n && ++p[j] > slots_[j].steps; ++j) p[j] = 0;
  }
  // Backwards over the progress vectors: every step raises the index.
  value_.assign(n * states_, 0.0);
  const bool done = backwards(
      [&](std::size_t idx, const int* p) {
        // Each next block's cost past its travel, read once for every
        // `from` (the table reads dominate the construction).
        const double u = unrevealed_[idx];
        double after[kMaxContainers + 1];
        int steps[kMaxContainers + 1];
        const int ns = u > 0 ? next_blocks(idx, p, value_, after, steps) : 0;
        for (std::size_t from = 0; from < n; ++from) {
          double best = u > 0 ? kInf : 0.0;
          const std::vector<double>& t = travel_[slots_[from].keyplace];
          for (int i = 0; i < ns; ++i) best = std::min(best, u * t[slots_[steps[i]].keyplace] + after[i]);
          value_[from * states_ + idx] = best;
        }
      },
      stop, threads);
  if (!done) {
    slots_.clear();
    mask_ = 0;
    std::vector<double>().swap(value_);
  }
}

/// From key-place `from`: go to slot j's key-place, take its next block
/// (its own weight revealed along it, the rest waiting all of it), then
/// the best onwards.
double PatternBound::step_value(int from, std::size_t idx, std::size_t j, int p) const {
  const Slot& s = slots_[j];
  const Block& b = s.block[p];
  const double u = unrevealed_[idx];
  return u * travel_[from][s.keyplace] + b.internal + (u - b.gain) * b.time + value_[j * states_ + idx + stride_[j]];
}

double PatternBound::value_at(int at, std::size_t idx) const {
  if (!(unrevealed_[idx] > 0)) return 0.0;
  if (const int j = slot_at_[at]; j >= 0) return value_[static_cast<std::size_t>(j) * states_ + idx];
  double best = kInf;
  std::size_t rest = idx;
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    const int p = static_cast<int>(rest % (slots_[j].steps + 1));
    rest /= slots_[j].steps + 1;
    if (p < slots_[j].steps) best = std::min(best, step_value(at, idx, j, p));
  }
  return best;
}

void PatternBound::build_outside(const std::vector<int>& outside, double weight, const Termination* stop,
                                 int threads) {
  std::vector<double>().swap(value_outside_);
  outside_ = outside;
  outside_weight_ = weight;
  if (!active() || outside.empty() || outside.size() > 64 || !(weight > 0)) return;
  const std::size_t n = slots_.size();
  value_outside_.assign(n * states_, 0.0);
  const bool done = backwards(
      [&](std::size_t idx, const int* p) {
        // V_P at each outside key-place (value_at, with the digits at hand).
        double at_outside[64];
        for (std::size_t o = 0; o < outside.size() && o < 64; ++o) {
          const int c = outside[o];
          double v;
          if (!(unrevealed_[idx] > 0)) v = 0.0;
          else if (const int j = slot_at_[c]; j >= 0) v = value_[static_cast<std::size_t>(j) * states_ + idx];
          else {
            v = kInf;
            for (std::size_t j = 0; j < n; ++j)
              if (p[j] < slots_[j].steps) v = std::min(v, step_value(c, idx, j, p[j]));
          }
          at_outside[o] = v;
        }
        // As in build: each next block's cost past its travel, read once.
        const double u = unrevealed_[idx];
        double after[kMaxContainers + 1];
        int steps[kMaxContainers + 1];
        const int ns = next_blocks(idx, p, value_outside_, after, steps);
        for (std::size_t from = 0; from < n; ++from) {
          const std::vector<double>& t = travel_[slots_[from].keyplace];
          // Go to an outside key-place (the weight revealed there, then P alone)...
          double best = kInf;
          for (std::size_t o = 0; o < outside.size(); ++o)
            best = std::min(best, (u + weight) * t[outside[o]] + at_outside[o]);
          // ... or take a block of P first.
          for (int i = 0; i < ns; ++i) best = std::min(best, (u + weight) * t[slots_[steps[i]].keyplace] + after[i]);
          value_outside_[from * states_ + idx] = best;
        }
      },
      stop, threads);
  if (!done) std::vector<double>().swap(value_outside_);
}

/// As step_value, with the outside weight waiting for the travel too.
double PatternBound::outside_step(int from, std::size_t idx, std::size_t j, int p) const {
  const Slot& s = slots_[j];
  const Block& b = s.block[p];
  const double u = unrevealed_[idx];
  return (u + outside_weight_) * travel_[from][s.keyplace] + b.internal + (u - b.gain) * b.time +
         value_outside_[j * states_ + idx + stride_[j]];
}

double PatternBound::outside_at(int at, std::size_t idx) const {
  if (const int j = slot_at_[at]; j >= 0) return value_outside_[static_cast<std::size_t>(j) * states_ + idx];
  double best = kInf;
  for (int c : outside_) best = std::min(best, (unrevealed_[idx] + outside_weight_) * travel_[at][c] + value_at(c, idx));
  std::size_t rest = idx;
  for (std::size_t j = 0; j < slots_.size(); ++j) {
    const int p = static_cast<int>(rest % (slots_[j].steps + 1));
    rest /= slots_[j].steps + 1;
    if (p < slots_[j].steps) best = std::min(best, outside_step(at, idx, j, p));
  }
  return best;
}

double PatternBound::solve_outside(int at, const std::vector<int>& progress) const {
  std::vector<int> p(slots_.size());
  for (std::size_t j = 0; j < slots_.size(); ++j) p[j] = slots_[j].digit[progress[slots_[j].container]];
  std::vector<int> ends(slots_.size());
  std::function<double(int)> rec = [&](int where) {
    double left = 0;
    for (std::size_t j = 0; j < slots_.size(); ++j)
      for (int i = p[j]; i < slots_[j].steps; ++i) left += slots_[j].block[i].gain;
    double best = kInf;
    for (int c : outside_) {
      std::vector<int> prog(progress);
      for (std::size_t j = 0; j < slots_.size(); ++j) {
        // Back to plan indices at those block ends.
        int end = 0;
        for (int i = 0; i < p[j]; ++i) end += slots_[j].block[i].steps;
        prog[slots_[j].container] = end;
      }
      best = std::min(best, (left + outside_weight_) * travel_[where][c] + solve(c, prog));
    }
    for (std::size_t j = 0; j < slots_.size(); ++j) {
      if (p[j] >= slots_[j].steps) continue;
      const Block& b = slots_[j].block[p[j]];
      const double step = (left + outside_weight_) * travel_[where][slots_[j].keyplace] + b.internal + (left - b.gain) * b.time;
      ++p[j];
      best = std::min(best, step + rec(slots_[j].keyplace));
      --p[j];
    }
    return best;
  };
  return rec(at);
}

double PatternBound::solve(int at, const std::vector<int>& progress) const {
  // Every interleaving of the remaining steps, by recursion.
  std::vector<int> p(slots_.size());
  for (std::size_t j = 0; j < slots_.size(); ++j) p[j] = slots_[j].digit[progress[slots_[j].container]];
  std::function<double(int)> rec = [&](int where) {
    double left = 0;
    for (std::size_t j = 0; j < slots_.size(); ++j)
      for (int i = p[j]; i < slots_[j].steps; ++i) left += slots_[j].block[i].gain;
    if (!(left > 0)) return 0.0;
    double best = kInf;
    for (std::size_t j = 0; j < slots_.size(); ++j) {
      if (p[j] >= slots_[j].steps) continue;
      const Block& b = slots_[j].block[p[j]];
      const double step = left * travel_[where][slots_[j].keyplace] + b.internal + (left - b.gain) * b.time;
      ++p[j];
      best = std::min(best, step + rec(slots_[j].keyplace));
      --p[j];
    }
    return best;
  };
  return rec(at);
}

}  // namespace objsearch::omega2::detail
