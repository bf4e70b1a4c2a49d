#pragma once
// The files of a run folder (docs/run-outputs.md): the tidy CSV tables, the
// resolved configuration and the provenance, each written to a temporary
// name and renamed into place.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/number_text.h"

#include "learning/experiment/trial.h"

namespace tooluse::learning {

// Shortest text that reads back to the same double: core/number_text.h.
using core::format_number;

// exploration.csv, behaviours.csv, interests.csv, babbling.csv,
// tool_choices.csv, sphere_positions.csv.
void write_tables(const Trial& trial, const std::filesystem::path& dir);
// Pretty JSON with a final newline (deterministic: keys sorted).
void write_json(const std::filesystem::path& path, const nlohmann::json& j);
// A JSON file of a run folder; InputError naming it when it cannot be read
// or is not JSON.
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace tooluse::learning
