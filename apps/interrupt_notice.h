#pragma once
// What a run or a sweep says when Ctrl-C (SIGINT) or SIGTERM (Slurm's time
// limit) stops it: how to go on. The signal still ends the process at once,
// as it did without a handler, with its own status (the shell's 130 and
// 143): nothing runs on the way out but the one write of the notice, so
// every file is as a kill leaves it (written to a temporary name and
// renamed: whole or absent).
#include <string>

namespace tooluse::apps {

// From now on, SIGINT and SIGTERM write "<who>: stopped by SIGINT; resume
// it with: <command>" (a line of its own on a terminal, whose progress line
// is rewritten in place) to standard error, then end the process by that
// signal. A signal the process was started ignoring stays ignored. A
// second call replaces the notice.
void announce_resume_on_signal(const std::string& who, const std::string& command);

}  // namespace tooluse::apps
