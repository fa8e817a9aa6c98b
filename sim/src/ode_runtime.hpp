// ODE's process-wide initialisation, shared by all worlds.
#pragma once

namespace gaitforge::sim {

// Initialises ODE on first use (dInitODE2 is reference-counted by ODE itself) and gives the
// calling thread its collision data. Call before touching ODE on a thread.
void ode_acquire();
// Balances one ode_acquire(); ODE closes when the last world is gone.
void ode_release();
// Gives the calling thread ODE's per-thread collision data if it has none yet.
void ode_prepare_thread();

}  // namespace gaitforge::sim
