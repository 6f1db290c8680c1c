#pragma once
// How the process keeps memory that it frees. The engine frees and allocates arrays of many
// megabytes at every neighbour rebuild (the new contact tables, the candidate lists) and when
// the threads' domains are arranged again. By default glibc's allocator gives such blocks back
// to the operating system (munmap, heap trimming), so the next ones are first touched page by
// page: a page fault per 4 KiB, which on a virtual machine can cost several microseconds each
// (about 1000 faults, some ten milliseconds, per rebuild of a 10,000-particle table). Kept
// instead, freed memory is reused by the next allocations without a fault.

namespace granlab {

// Freed memory stays with the process for reuse: large blocks come from the heap (up to the
// allocator's limit, 32 MiB on 64-bit glibc) and the heap is not trimmed. Call once, at the
// start of main, before any thread starts. Changes no result; without glibc, does nothing.
void keep_freed_memory();

}  // namespace granlab
