#pragma once
// Facts for provenance files (never for results): the wall clock and the host.
#include <string>

namespace tooluse::core {

// The current UTC time as "2026-12-13T08:25:00Z".
std::string utc_now_iso();
// The machine's host name ("unknown" if it cannot be read).
std::string host_name();
// "HH:MM:SS" local time, for progress lines in logs.
std::string local_clock();
// The running program's absolute path (/proc/self/exe), "" if it cannot be read.
std::string executable_path();

}  // namespace tooluse::core
