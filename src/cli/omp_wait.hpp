#pragma once
// How OpenMP threads wait at barriers (before any work starts).

namespace granlab::cli {

// The number of spins (libgomp's GOMP_SPINCOUNT) an OpenMP thread waits at a barrier before
// it sleeps. A step has a few parallel regions, each ended by a barrier; a thread that goes to
// sleep at once (OMP_WAIT_POLICY=passive) must be woken by a system call at the next region,
// which on the project's virtual machines cost 7–9 % of the time of a two-thread step at 10k
// spheres. Spinning a little longer than a region takes is 15–17 % faster there (10k static
// benchmark, 2 threads, 500 steps: 0.42–0.45 s against 0.51–0.55 s passive; 1 thread
// 0.68 s). On a machine shared with another busy process spinning is up to 2× slower than one
// thread, so the engine runs with the thread governor (engine/thread_governor.hpp), which
// falls back to one thread there.
inline constexpr const char* kSpinCount = "10000";

// When `threads` ≥ 2 and the caller has chosen neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT,
// re-executes the process once with GOMP_SPINCOUNT=kSpinCount (libgomp reads it when it
// starts; the same arguments, from /proc/self/cmdline). Returns when nothing is to be done or
// the re-execution failed.
void prefer_short_spin(int threads);

}  // namespace granlab::cli
