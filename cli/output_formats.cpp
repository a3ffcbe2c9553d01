// CSV and JSON rendering. Numbers are formatted with snprintf into a local buffer (no
// locale-dependent streams), and JSON strings are escaped by hand: file names may hold
// quotes, backslashes, control bytes or bytes that are not UTF-8.
#include "output_formats.hpp"

#include <cstdio>

namespace fastcorner::cli {

namespace {

void append_keypoint_csv(std::string& out, const Keypoint& k) {
  char line[48];
  int n = std::snprintf(line, sizeof line, "%d,%d,%d\n", k.x, k.y, k.score);
  out.append(line, static_cast<std::size_t>(n));
}

// The length of the well-formed UTF-8 sequence at t[i] (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or 0.
std::size_t utf8_sequence(const std::string& t, std::size_t i) {
  auto byte = [&t](std::size_t k) { return k < t.size() ? static_cast<unsigned char>(t[k]) : 0u; };
  const unsigned c = byte(i);
  auto continuation = [&](std::size_t k, unsigned low = 0x80, unsigned high = 0xbf) {
    return byte(k) >= low && byte(k) <= high;
  };
  if (c < 0x80) return 1;
  if (c >= 0xc2 && c <= 0xdf) return continuation(i + 1) ? 2 : 0;
  if (c >= 0xe0 && c <= 0xef) {
    const unsigned low = c == 0xe0 ? 0xa0 : 0x80, high = c == 0xed ? 0x9f : 0xbf;
    return continuation(i + 1, low, high) && continuation(i + 2) ? 3 : 0;
  }
  if (c >= 0xf0 && c <= 0xf4) {
    const unsigned low = c == 0xf0 ? 0x90 : 0x80, high = c == 0xf4 ? 0x8f : 0xbf;
    return continuation(i + 1, low, high) && continuation(i + 2) && continuation(i + 3) ? 4 : 0;
  }
  return 0;
}

// JSON text must be Unicode: well-formed UTF-8 passes through, and each byte that is not
// part of it (a file name is any bytes) becomes U+FFFD, so the document stays valid.
void append_json_string(std::string& out, const std::string& text) {
  out += '"';
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20) {
          char escaped[8];
          std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
          out += escaped;
        } else if (const std::size_t n = utf8_sequence(text, i)) {
          out.append(text, i, n);
          i += n;
          continue;
        } else {
          out += "\\ufffd";
        }
    }
    ++i;
  }
  out += '"';
}

void append_int(std::string& out, long long value) {
  char number[24];
  int n = std::snprintf(number, sizeof number, "%lld", value);
  out.append(number, static_cast<std::size_t>(n));
}

}  // namespace

std::string render_csv(const std::vector<Keypoint>& keypoints) {
  std::string out;
  out.reserve(10 + keypoints.size() * 14);
  out += "x,y,score\n";
  for (const Keypoint& k : keypoints) append_keypoint_csv(out, k);
  return out;
}

std::string render_json(const DetectArguments& a, int width, int height, const char* kernel,
                        const std::vector<Keypoint>& keypoints) {
  std::string out;
  out.reserve(512 + keypoints.size() * 40);
  out += "{\n  \"image\": {\"path\": ";
  append_json_string(out, a.image_path);
  out += ", \"width\": ";
  append_int(out, width);
  out += ", \"height\": ";
  append_int(out, height);
  out += "},\n  \"options\": {\"pattern\": ";
  append_json_string(out, pattern_name(a.options.pattern));
  out += ", \"threshold\": ";
  append_int(out, a.options.threshold);
  out += ", \"comparison\": ";
  append_json_string(out, comparison_name(a.options.comparison));
  out += ", \"score\": ";
  append_json_string(out, score_name(a.options.score));
  out += ", \"nms\": ";
  append_json_string(out, nms_name(a.options.nms));
  out += ", \"kernel\": ";
  append_json_string(out, a.kernel);
  out += ", \"threads\": ";
  append_int(out, a.options.threads);
  out += "},\n  \"kernel\": ";
  append_json_string(out, kernel ? kernel : "");
  // What `auto` means in this process, and whether FASTCORNER_KERNEL was honoured.
  const DispatchInfo dispatch = dispatch_info();
  out += ",\n  \"dispatch\": {\"auto\": ";
  append_json_string(out, dispatch.active_kernel);
  out += ", \"basis\": ";
  append_json_string(out, dispatch.basis);
  out += ", \"FASTCORNER_KERNEL\": ";
  append_json_string(out, dispatch.requested);
  out += ", \"fallback_reason\": ";
  append_json_string(out, dispatch.fallback_reason);
  out += "}";
  out += ",\n  \"count\": ";
  append_int(out, static_cast<long long>(keypoints.size()));
  out += ",\n  \"keypoints\": [";
  for (std::size_t i = 0; i < keypoints.size(); ++i) {
    const Keypoint& k = keypoints[i];
    char item[80];
    int n = std::snprintf(item, sizeof item, "%s\n    {\"x\": %d, \"y\": %d, \"score\": %d}",
                          i == 0 ? "" : ",", k.x, k.y, k.score);
    out.append(item, static_cast<std::size_t>(n));
  }
  out += keypoints.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace fastcorner::cli
