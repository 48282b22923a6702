// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <functional>

namespace autonav::core {

// The number of threads to use for `requested` (0: one per hardware thread, at least one).
int ThreadCount(int requested);

// Calls body(i) for every i in [0, count), on `threads` threads (ThreadCount), each taking the
// next index as it becomes free. The calls must not depend on each other: each writes its own
// result, so that what they compute is the same for any thread count. An exception thrown by a
// call is rethrown here (the first one) after every thread has stopped.
void ParallelFor(size_t count, int threads, const std::function<void(size_t)>& body);

}  // namespace autonav::core
