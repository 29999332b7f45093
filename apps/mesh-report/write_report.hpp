#pragma once
// report.json: the quality report's file (not a state; schemas/report.schema.json).

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace specquad::apps {

/// Writes `doc` (pretty-printed) to `file` atomically: into `<file>.tmp-<pid>` in the same
/// directory, fsynced, then renamed over `file`. Throws IoError if any step fails (the temporary
/// file is removed).
void write_json_atomically(const std::filesystem::path& file, const nlohmann::ordered_json& doc);

}  // namespace specquad::apps
