#pragma once

namespace radlab {

// Starts the thread pool that the solvers, the gather and the tracers share (TBB's). Its first
// parallel loop opens TBB's allocator and worker libraries (dlopen), and the dynamic loader
// serves one thread at a time: started while another thread opens a large library
// (HeadlessRendererPreload: Mesa and LLVM, 30 ms), that first loop waits for all of it (the Cornell
// box's meshing took 21–35 ms instead of 5). Cheap once started; a no-op after the first call.
void start_thread_pool();

}  // namespace radlab
