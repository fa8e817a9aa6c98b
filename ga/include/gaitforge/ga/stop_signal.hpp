// Ctrl-C and SIGTERM as a request to stop cleanly, polled by the coordinator and executors.
#pragma once

namespace gaitforge::ga {

// Installs handlers for SIGINT and SIGTERM (and ignores SIGPIPE); a second signal still only
// sets the flag, so the clean stop always runs.
void install_stop_handlers();
bool stop_requested();
int stop_signal_number();

}  // namespace gaitforge::ga
