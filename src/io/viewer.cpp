// The self-contained HTML viewer: the motions' FK joint positions as JSON (float32 arrays in
// base64) followed by the three.js viewer bundle (web/dist/viewer.bundle.js, embedded at build time
// by cmake/embed_text.cmake). The page itself is built by the bundle (web/src/viewer.js).
#include <nlohmann/json.hpp>

#include "arflow/body.h"
#include "arflow/errors.h"
#include "arflow/pair_layout.h"
#include "arflow/render.h"
#include "arflow/version.h"
#include "files.h"

namespace arflow {

extern const char kViewerBundle[];  // generated from web/dist/viewer.bundle.js

namespace {

std::string base64(const void* data, size_t size) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (size_t i = 0; i < size; i += 3) {
    const uint32_t n = (uint32_t(bytes[i]) << 16) | (i + 1 < size ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < size ? bytes[i + 2] : 0);
    out += digits[(n >> 18) & 63];
    out += digits[(n >> 12) & 63];
    out += i + 1 < size ? digits[(n >> 6) & 63] : '=';
    out += i + 2 < size ? digits[n & 63] : '=';
  }
  return out;
}

// joints: [T,55,3] float32 -> base64 of its little-endian bytes
std::string joints_base64(const torch::Tensor& joints) {
  auto c = joints.to(torch::kFloat32).contiguous();
  return base64(c.data_ptr<float>(), c.numel() * sizeof(float));
}

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

// JSON inside <script>: no '<' at all (`</script` would close the element, `<!--<script` would
// hide its end); \u003c is the same character to the JSON parser.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) out += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return out;
}

nlohmann::json skeleton_data(const std::string& title, double fps) {  // what both pages draw with
  return {{"title", title},
          {"fps", fps},
          {"parents", kParents},
          {"radii", kCapsuleRadius},
          {"colors", {{"actor", hex(kActorBlue)}, {"reactor", hex(kReactorGreen)}}},
          {"arflow", ARFLOW_VERSION}};
}

// The page: `data` as JSON, then the bundle, which builds the page from it (web/src/main.js).
std::string page_html(const nlohmann::json& data) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
         "<meta name=\"generator\" content=\"arflow " ARFLOW_VERSION
         "\">\n<title>arflow</title>\n</head>\n<body>\n"
         "<script type=\"application/json\" id=\"arflow-data\">" +
         script_safe(data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) + "</script>\n<script>\n" +
         kViewerBundle + "\n</script>\n</body>\n</html>\n";
}

}  // namespace

std::string live_page_html(const std::vector<LiveActor>& actors, const Skeleton& skeleton,
                           const LivePageSettings& settings) {
  auto data = skeleton_data(settings.title, settings.fps);
  data["live"] = {{"steps", settings.steps}, {"re_guid", settings.re_guid}, {"beta", settings.beta}};
  auto rest = skeleton.rest_joints.to(torch::kFloat32).contiguous();
  data["rest"] = std::vector<float>(rest.data_ptr<float>(), rest.data_ptr<float>() + rest.numel());
  data["actors"] = nlohmann::json::array();
  for (const auto& actor : actors) {
    auto person = check_motion(actor.person, actor.name).data;
    if (person.dim() != 3 || person.size(-1) != 3) fail(actor.name, "a live page's actor is one person [T,56,3]");
    auto c = person.to(torch::kFloat32).contiguous();
    data["actors"].push_back({{"name", actor.name},
                              {"frames", c.size(0)},
                              {"motion", base64(c.data_ptr<float>(), c.numel() * sizeof(float))}});
  }
  return page_html(data);
}

std::string viewer_html(const std::vector<ViewerMotion>& motions, const Skeleton& skeleton, double fps,
                        const std::string& title) {
  if (motions.empty()) fail("viewer", "no motions to show");
  auto data = skeleton_data(title, fps);
  data["samples"] = nlohmann::json::array();
  for (const auto& motion : motions) {
    auto pair = check_motion(motion.pair, motion.name).data;
    if (pair.dim() != 3 || pair.size(-1) != 6) fail(motion.name, "the viewer shows pairs [T,56,6]");
    auto joints = pair_joints(skeleton, pair);  // [T,2,55,3]
    auto hits = penetrating_frames(joints).to(torch::kInt32).contiguous();
    data["samples"].push_back(
        {{"name", motion.name},
         {"frames", pair.size(0)},
         {"actor", joints_base64(joints.select(1, 0))},
         {"reactor", joints_base64(joints.select(1, 1))},
         {"penetrating", std::vector<int>(hits.data_ptr<int>(), hits.data_ptr<int>() + hits.numel())}});
  }
  return page_html(data);
}

void write_viewer(const std::string& path, const std::vector<ViewerMotion>& motions, const Skeleton& skeleton,
                  double fps, const std::string& title) {
  write_file_atomic(path, viewer_html(motions, skeleton, fps, title));
}

}  // namespace arflow
