// SPDX-License-Identifier: MIT
#pragma once

#include <sys/types.h>

#include <string>

namespace autonav::core {

// What a run leaves behind when it is interrupted: temporary files and child processes. Both are
// registered here while they exist, so that the handler InstallSignalCleanup() installs can
// remove the files and kill the children before the process ends on SIGINT, SIGTERM or SIGHUP
// (exit status 128 + the signal: 130, 143, 129). The handler only makes async-signal-safe calls.
//
// A forked child that goes on running library code calls ForgetInheritedCleanup() first: the
// parent's files and children are not its own.

// Installs the handler for SIGINT, SIGTERM and SIGHUP; a signal that was ignored (a background
// job's SIGINT) stays ignored. Idempotent.
void InstallSignalCleanup();

// Registers a temporary file; returns a slot for ReleaseTemp (−1 when every slot is taken: the
// file is then simply not removed on a signal).
int RegisterTemp(const std::string& path);
// Forgets the slot (the file was renamed into place or removed by its owner).
void ReleaseTemp(int slot);

// Registers a child process; `group` when it leads its own process group (the whole group is
// killed). Returns a slot for ReleaseChild.
int RegisterChild(pid_t pid, bool group);
void ReleaseChild(int slot);

// In a forked child: drops the registrations inherited from the parent.
void ForgetInheritedCleanup();

// In a forked child, before exec or before running library code: asks the kernel to send
// `signal` to this process when its parent dies (even by SIGKILL), and ends it now when the
// parent is already gone. `parent` is getpid() of the parent, taken before fork(). A child that
// has children of its own (registered here) takes SIGTERM, so that its handler kills them too;
// a process about to exec takes SIGKILL.
void DieWithParent(pid_t parent, int signal = 9 /* SIGKILL */);

}  // namespace autonav::core
