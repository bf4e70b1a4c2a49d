#pragma once
// The checks every command makes before it writes into a folder it was
// given (`run --out`, `sweep --out` and its trial folders, `render
// --frames`; the report makes the same ones in Python,
// apps/report/tooluse_report/output.py): a command writes into a new or
// empty folder, or into one it wrote itself, and never into a folder that
// another command owns and may delete or replace whole. docs/reliability.md
// lists what each command writes and what it refuses.
#include <filesystem>
#include <string>

namespace tooluse::core {

// A folder holding this file, tooluse's (is_run_folder), is a run folder
// (`tooluse run`, a sweep's trial): the report reads it as a run, and a
// finished run removes its `.checkpoint` folder whole.
inline constexpr const char* kRunConfigName = "config.json";
// The file `tooluse report` leaves in every report folder it writes; the
// next report into that folder replaces it whole.
inline constexpr const char* kReportMarkerName = ".tooluse-report";

// `path` made absolute (against the working folder) with its existing part
// resolved (symbolic links, ".", ".."), the rest appended normalised: two
// spellings of one folder (`$(pwd)` and `.`, `../x` and `x` from its
// parent, a symbolic link and its target) give the same path.
std::filesystem::path resolved_path(const std::filesystem::path& path);

// Whether `folder` holds a config.json that tooluse wrote: a JSON object
// naming a condition and a seed. Another program's config.json (a project's
// own, in a folder above a sweep) does not make a run folder.
bool is_run_folder(const std::filesystem::path& folder);

// Throws InputError if `folder` lies inside a run folder or a report folder
// (a folder above it, after resolving, is a run folder or holds
// .tooluse-report):
// what was written there would end inside another run's files, or be
// deleted with a report replaced. `option` names where `folder` came from
// ("--out", "--frames"), for the message.
void refuse_inside_run_or_report(const std::filesystem::path& folder, const std::string& option);

}  // namespace tooluse::core
