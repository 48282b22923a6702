// SPDX-License-Identifier: MIT
#include "autonav/slam/stack_cache.h"

#include <chrono>

#include "autonav/core/stopwatch.h"

namespace autonav::slam {
namespace {

size_t BytesOf(const PrecomputationStack& stack) { return stack.bytes(); }

}  // namespace

StackCache::StackCache(int depth, size_t budget) : depth_(depth), budget_(budget) {}

std::shared_ptr<const PrecomputationStack> StackCache::Get(int id, const ProbabilityGrid& grid) {
  std::promise<Stack> promise;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    auto it = index_.find(id);
    if (it != index_.end()) {
      held_.splice(held_.begin(), held_, it->second);
      std::shared_future<Stack> stack = held_.front().stack;
      lock.unlock();
      return stack.get();
    }
    held_.push_front({id, promise.get_future().share(), 0});
    index_[id] = held_.begin();
  }
  // Built outside the lock, so that other submaps' searches go on meanwhile.
  const auto start = std::chrono::steady_clock::now();
  auto stack = std::make_shared<const PrecomputationStack>(grid, depth_);
  const double seconds = core::SecondsSince(start);
  promise.set_value(stack);
  std::lock_guard<std::mutex> lock(mutex_);
  ++builds_;
  build_seconds_ += seconds;
  auto it = index_.find(id);
  if (it != index_.end() && it->second->bytes == 0) {
    it->second->bytes = BytesOf(*stack);
    bytes_ += it->second->bytes;
  }
  // Drop the least recently used beyond the budget, but never one still being built or this one.
  for (auto old = std::prev(held_.end()); bytes_ > budget_ && old != held_.begin();) {
    auto drop = old--;
    if (drop->bytes == 0 || drop->id == id) continue;
    bytes_ -= drop->bytes;
    index_.erase(drop->id);
    held_.erase(drop);
  }
  return stack;
}

void StackCache::Clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  held_.clear();
  index_.clear();
  bytes_ = 0;
}

size_t StackCache::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

long long StackCache::builds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return builds_;
}

double StackCache::build_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return build_seconds_;
}

}  // namespace autonav::slam
