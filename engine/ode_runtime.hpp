// ODE's process-wide and per-thread set-up (docs/design/ARCHITECTURE.md, "ODE rules"): the only
// global state the engine has, owned by main and by each worker thread.
#pragma once

namespace ctvsim::engine {

// Initialises ODE for the process (dInitODE2(0)) and closes it (dCloseODE) when destroyed.
// Create exactly one in main before any worker starts; destroy it after the workers have joined.
class OdeProcess {
 public:
  // @throws std::runtime_error when ODE cannot be initialised or one already exists.
  OdeProcess();
  ~OdeProcess();
  OdeProcess(const OdeProcess&) = delete;
  OdeProcess& operator=(const OdeProcess&) = delete;
};

// Allocates ODE's per-thread data (dAllocateODEDataForThread(dAllocateMaskAll)) for the calling
// thread. Each thread that runs engine::run holds one for as long as it runs jobs (the main thread
// included when it runs jobs itself). ODE frees the data when the thread exits or at dCloseODE.
class OdeThread {
 public:
  // @throws std::runtime_error when no OdeProcess exists or the allocation fails.
  OdeThread();
  OdeThread(const OdeThread&) = delete;
  OdeThread& operator=(const OdeThread&) = delete;
};

}  // namespace ctvsim::engine
