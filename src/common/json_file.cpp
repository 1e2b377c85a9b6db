// A JSON file read whole (json_file.h).
#include "json_file.h"

#include "arflow/errors.h"
#include "files.h"

namespace arflow {

nlohmann::json read_json_file(const std::string& path) {
  const std::string bytes = read_file_bytes(path);
  try {
    return nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    fail(path, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace arflow
