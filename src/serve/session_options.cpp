// The options of a /stream session from its URL's query (serve.h).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

#include "arflow/errors.h"
#include "arflow/guidance.h"
#include "arflow/serve.h"

namespace arflow {

namespace {

// %XX and '+' of a query value -> its characters; UserError for a broken escape.
std::string percent_decoded(const std::string& text, const std::string& key) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%') {
      char* end = nullptr;
      const std::string hex = text.substr(i + 1, 2);
      const long value = hex.size() == 2 ? std::strtol(hex.c_str(), &end, 16) : -1;
      if (value < 0 || end != hex.c_str() + 2) fail_field(key, "a broken %-escape in '" + text + "'");
      out += char(value);
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

// "a=1&b=2" -> {a: 1, b: 2}; UserError for a repeated key or a key without a value.
std::map<std::string, std::string> query_pairs(const std::string& query) {
  std::map<std::string, std::string> pairs;
  size_t at = 0;
  while (at <= query.size()) {
    const size_t end = std::min(query.find('&', at), query.size());
    const std::string item = query.substr(at, end - at);
    at = end + 1;
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    const std::string key = percent_decoded(item.substr(0, eq), "query");
    if (eq == std::string::npos) fail_field(key, "needs a value (" + key + "=...)");
    if (!pairs.emplace(key, percent_decoded(item.substr(eq + 1), key)).second) fail_field(key, "is given twice");
  }
  return pairs;
}

double number(const std::string& key, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || !std::isfinite(value))
    fail_field(key, "must be a number, got '" + text + "'");
  return value;
}

// An integer in [lo, hi]; UserError otherwise.
int64_t integer(const std::string& key, const std::string& text, double lo, double hi) {
  const double value = number(key, text);
  if (value != std::floor(value) || value < lo || value > hi)
    fail_field(key, "must be a whole number from " + std::to_string(int64_t(lo)) + " to " +
                        std::to_string(int64_t(hi)) + ", got '" + text + "'");
  return int64_t(value);
}

bool flag(const std::string& key, const std::string& text) {
  if (text == "1" || text == "true") return true;
  if (text == "0" || text == "false") return false;
  fail_field(key, "must be 0 or 1, got '" + text + "'");
}

}  // namespace

StreamOptions session_options(const std::string& query, const StreamOptions& defaults) {
  StreamOptions o = defaults;
  for (const auto& [key, value] : query_pairs(query)) {
    if (key == "steps") {
      o.generate.steps = int(integer(key, value, 1, 1000));
    } else if (key == "guidance") {
      o.generate.guidance.kind = parse_guidance(value);
    } else if (key == "beta") {
      o.generate.guidance.beta = number(key, value);
      if (o.generate.guidance.beta < 0 || o.generate.guidance.beta > 1)
        fail_field(key, "must be in [0,1], got '" + value + "'");
    } else if (key == "smoothing") {
      // check_smoothing's range (generate.h), written here: the fuzzed readers do not link generate.cpp.
      o.generate.smoothing = number(key, value);
      if (!(o.generate.smoothing >= 0 && o.generate.smoothing < 1))
        fail_field(key, "must be in [0,1), got '" + value + "'");
    } else if (key == "foot_lock") {
      o.generate.foot_lock = flag(key, value);
    } else if (key == "seed") {
      o.seed = uint64_t(integer(key, value, 0, 9007199254740992.0));  // 2^53: every seed JavaScript can write
    } else if (key == "reverse") {
      o.generate.reverse = flag(key, value);
    } else if (key == "context") {
      o.context = integer(key, value, 0, 1e9);
    } else if (key == "fade") {
      o.fade = integer(key, value, 0, 1e9);
    } else {
      fail_field(
          key,
          "is not a parameter of /stream (steps, guidance, beta, smoothing, foot_lock, seed, reverse, context, fade)");
    }
  }
  return o;
}

}  // namespace arflow
