// SPDX-License-Identifier: MIT
// Placeholder; filled in by the encoder work.
namespace autonav::smt {}
