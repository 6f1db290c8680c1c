#pragma once
// How long a cache line takes to go from one OpenMP thread's core to the other's: a property
// of the host at the moment of the run, not of the program. On the project's virtual machines
// it moves from minute to minute (the host places the two virtual cores near or far apart),
// and a two-thread step moves with it, since the threads exchange the lines of the particles
// and contacts near their boundary at every step (docs/benchmark.md, "What bounds each case").

#include <optional>

namespace granlab::cli {

// One-way transfer time [ns] of a line written by one thread and read by the other, from
// `round_trips` ping-pongs between two OpenMP threads; nullopt when fewer than two threads
// run, or when the other thread does not answer within the time limit (a busy machine).
std::optional<double> cross_thread_transfer_ns(int round_trips = 20000);

}  // namespace granlab::cli
