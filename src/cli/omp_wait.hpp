#pragma once
// How OpenMP threads wait at barriers (before any work starts).

namespace granlab::cli {

// OpenMP threads that wait at a barrier should sleep, not spin: on a shared machine a spinning
// thread steals the core from the thread everybody waits for (measured, 2 threads, load ~6:
// 500 steps 3.7–15 s spinning vs 1.9–2.7 s passive; 1 thread is unaffected). libgomp reads
// OMP_WAIT_POLICY when it starts, so when `threads` ≥ 2 and the caller has not chosen a
// policy, this re-executes the process once with OMP_WAIT_POLICY=passive (same arguments, from
// /proc/self/cmdline); it returns when nothing is to be done or the re-execution failed.
void prefer_passive_waiting(int threads);

}  // namespace granlab::cli
