#include "core/output_folder.h"

#include <fstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace tooluse::core {

namespace fs = std::filesystem;

fs::path resolved_path(const fs::path& path) {
  std::error_code ec;
  fs::path absolute = fs::absolute(path, ec);
  if (ec) absolute = path;
  fs::path resolved = fs::weakly_canonical(absolute, ec);
  // A part that cannot be examined (no permission): the path as written; the
  // write itself then names the problem.
  if (ec) resolved = absolute.lexically_normal();
  // "dir/" and "dir" alike: no empty last element.
  if (!resolved.has_filename() && resolved.has_parent_path() && resolved != resolved.root_path()) {
    resolved = resolved.parent_path();
  }
  return resolved;
}

bool is_run_folder(const fs::path& folder) {
  std::ifstream in(folder / kRunConfigName);
  if (!in) return false;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("condition") && j["condition"].is_string() &&
         j.contains("seed") && j["seed"].is_number_integer();
}

void refuse_inside_run_or_report(const fs::path& folder, const std::string& option) {
  const fs::path resolved = resolved_path(folder);
  for (fs::path above = resolved.parent_path(); !above.empty();
       above = above.parent_path()) {
    std::error_code ec;
    if (is_run_folder(above)) {
      throw InputError(option + " '" + folder.string() + "' lies inside the run folder '" +
                       above.string() + "' (it holds " + kRunConfigName +
                       "); choose a folder outside it");
    }
    if (fs::exists(above / kReportMarkerName, ec)) {
      throw InputError(option + " '" + folder.string() + "' lies inside the report folder '" +
                       above.string() + "', which the next `tooluse report` into it replaces "
                       "whole; choose a folder outside it");
    }
    if (above == above.root_path()) break;
  }
}

}  // namespace tooluse::core
