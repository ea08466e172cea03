#pragma once
// SIGINT/SIGTERM ask a long run to stop cleanly (write a checkpoint, flush, exit) instead of
// dying mid-write. The flag is the one process-wide state wecsph allows: a signal handler can
// reach nothing else (it cannot be handed an object), and a signal is process-wide by nature.
namespace wec::sph::io {

// Installs the handlers (idempotent). A second signal of the same kind more than a second after
// the first restores the default action and re-raises it, so a stuck run can still be killed by
// Ctrl-C twice; one within the second is the same request arriving twice (Ctrl-C reaches the
// process group, and a parent `wec calibrate` passes the signal on to its `wec run` as well).
void install_stop_handlers();
// True once SIGINT or SIGTERM arrived after install_stop_handlers().
bool stop_requested();
// Which signal asked (0 if none); lets a caller report "stopped by SIGTERM".
int stop_signal();
// Clears the flag (tests, or a caller that handled the request and goes on).
void clear_stop_request();

}  // namespace wec::sph::io
