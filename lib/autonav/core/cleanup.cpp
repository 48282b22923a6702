// SPDX-License-Identifier: MIT
#include "autonav/core/cleanup.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace autonav::core {
namespace {

// Fixed arrays of atomics: the handler may run at any moment, so it must read them without
// locks, and registration must never allocate inside it. A path is copied into its slot.
constexpr int kTempSlots = 64;
constexpr int kPathBytes = 4096;
struct TempSlot {
  std::atomic<bool> used{false};
  std::atomic<bool> live{false};  // the path is complete and the file is to be removed
  char path[kPathBytes];
};
TempSlot g_temps[kTempSlots];

constexpr int kChildSlots = 64;
struct ChildSlot {
  std::atomic<bool> used{false};
  std::atomic<pid_t> pid{0};  // negative: a process group
};
ChildSlot g_children[kChildSlots];

std::atomic<int> g_caught{0};
std::atomic<bool> g_installed{false};

void Cleanup() {
  for (ChildSlot& c : g_children) {
    const pid_t pid = c.pid.load();
    if (pid != 0) kill(pid, SIGKILL);
  }
  for (TempSlot& t : g_temps)
    if (t.live.load()) unlink(t.path);
}

void Handle(int signal) {
  int expected = 0;
  // A second signal while the first is handled changes nothing.
  if (!g_caught.compare_exchange_strong(expected, signal)) return;
  Cleanup();
  _exit(128 + signal);
}

}  // namespace

void InstallSignalCleanup() {
  if (g_installed.exchange(true)) return;
  struct sigaction action {};
  action.sa_handler = Handle;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    sigaction(s, nullptr, &previous);
    if (previous.sa_handler != SIG_IGN) sigaction(s, &action, nullptr);
  }
}

int RegisterTemp(const std::string& path) {
  if (path.size() >= static_cast<size_t>(kPathBytes)) return -1;
  for (int k = 0; k < kTempSlots; ++k) {
    bool expected = false;
    if (!g_temps[k].used.compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_temps[k].path, path.c_str(), path.size() + 1);
    g_temps[k].live.store(true);
    return k;
  }
  return -1;
}

void ReleaseTemp(int slot) {
  if (slot < 0 || slot >= kTempSlots) return;
  g_temps[slot].live.store(false);
  g_temps[slot].used.store(false);
}

int RegisterChild(pid_t pid, bool group) {
  for (int k = 0; k < kChildSlots; ++k) {
    bool expected = false;
    if (!g_children[k].used.compare_exchange_strong(expected, true)) continue;
    g_children[k].pid.store(group ? -pid : pid);
    return k;
  }
  return -1;
}

void ReleaseChild(int slot) {
  if (slot < 0 || slot >= kChildSlots) return;
  g_children[slot].pid.store(0);
  g_children[slot].used.store(false);
}

void ForgetInheritedCleanup() {
  for (TempSlot& t : g_temps) t.live.store(false), t.used.store(false);
  for (ChildSlot& c : g_children) c.pid.store(0), c.used.store(false);
  g_caught.store(0);
}

void DieWithParent(pid_t parent, int signal) {
  prctl(PR_SET_PDEATHSIG, signal);
  if (getppid() != parent) _exit(128 + SIGKILL);  // the parent died before prctl took effect
}

}  // namespace autonav::core
