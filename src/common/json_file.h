#pragma once
// A JSON file read whole (config.json, sampling.json, roles.json, recognizer configs).
#include <string>

#include <nlohmann/json.hpp>

namespace arflow {

// UserError "<path>: cannot open (...)" when it is missing or unreadable, "<path>: not valid
// JSON: ..." when it does not parse.
nlohmann::json read_json_file(const std::string& path);

}  // namespace arflow
