// Signal dispositions of the `pathrail` command, set once at the start of main.
#pragma once

namespace pathrail::cli {

/// SIGPIPE ignored (a closed pipe is EPIPE from write, which ends the verb quietly); SIGXFSZ
/// ignored (a file size limit is EFBIG, an ordinary write error with a message); SIGINT, SIGTERM,
/// SIGHUP and SIGQUIT unlink the temporary of an -o file being written
/// (remove_pending_temporaries), then end the program as the signal would have.
void install_signal_handlers();

}  // namespace pathrail::cli
