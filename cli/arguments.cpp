// Parses `fastcorner detect IMAGE [--flag VALUE]...` (also `--flag=VALUE`). Values are
// checked for form here (an integer, a known name); ranges the library defines (threshold
// 0..255, or 1..255 for inclusive; score none only with nms none) are left to the library,
// so its message is the one the user sees.
#include "arguments.hpp"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace fastcorner::cli {

namespace {

bool parse_int(const std::string& text, long min, long max, int& out) {
  // digits with an optional minus, nothing else (strtol would also take blanks and a plus)
  if (text.empty() || !(text[0] == '-' || (text[0] >= '0' && text[0] <= '9'))) return false;
  errno = 0;
  char* end = nullptr;
  long value = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end == text.c_str() || *end != '\0' || value < min || value > max)
    return false;
  out = static_cast<int>(value);
  return true;
}

template <typename Enum>
bool parse_choice(const std::string& text, const char* (*name)(Enum), int count, Enum& out) {
  for (int i = 0; i < count; ++i) {
    if (text == name(static_cast<Enum>(i))) {
      out = static_cast<Enum>(i);
      return true;
    }
  }
  return false;
}

bool bad_value(const std::string& flag, const std::string& value, const char* expected,
               std::string& error) {
  error = "invalid value '" + value + "' for " + flag + " (expected " + expected + ")";
  return false;
}

// The options of detect that take a value.
const char* const kValued[] = {"--pattern", "--threshold", "--comparison", "--score",
                               "--nms",     "--kernel",    "--threads",    "--format",
                               "--output",  "--overlay",   "--repeat"};
bool takes_value(const std::string& flag) {
  for (const char* k : kValued)
    if (flag == k) return true;
  return false;
}

bool parse_detect(int argc, char** argv, int first, DetectArguments& d, std::string& error) {
  auto take_image = [&](const std::string& arg) {
    if (arg.empty()) {
      error = "empty IMAGE argument";
      return false;
    }
    if (!d.image_path.empty()) {
      error = "unexpected extra argument '" + arg + "' (one IMAGE only)";
      return false;
    }
    d.image_path = arg;
    return true;
  };
  for (int i = first; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() < 2 || arg.compare(0, 2, "--") != 0 || arg == "--") {
      if (arg == "--") {  // everything after is a file name
        for (++i; i < argc; ++i)
          if (!take_image(argv[i])) return false;
        break;
      }
      if (arg.size() > 1 && arg[0] == '-') {
        error = "unknown option '" + arg + "'";
        return false;
      }
      if (!take_image(arg)) return false;
      continue;
    }
    std::string flag = arg, value;
    bool has_inline_value = false;
    std::size_t eq = arg.find('=');
    if (eq != std::string::npos) {
      flag = arg.substr(0, eq);
      value = arg.substr(eq + 1);
      has_inline_value = true;
    }
    if (flag == "--quiet") {
      if (has_inline_value) {
        error = "--quiet takes no value";
        return false;
      }
      d.quiet = true;
      continue;
    }
    if (!takes_value(flag)) {
      error = "unknown option '" + flag + "'";
      return false;
    }
    if (!has_inline_value) {
      if (i + 1 >= argc) {
        error = "option " + flag + " needs a value";
        return false;
      }
      value = argv[++i];
      // `--output --quiet` is a forgotten value, not a file named --quiet
      if (value.compare(0, 2, "--") == 0) {
        error = "option " + flag + " needs a value, not the option '" + value + "' (write " + flag +
                "=" + value + " to mean that value)";
        return false;
      }
    }
    Options& o = d.options;
    if (flag == "--pattern") {
      if (!parse_choice<Pattern>(value, pattern_name, static_cast<int>(Pattern::p5_8) + 1, o.pattern))
        return bad_value(flag, value, "9_16, 10_16, 11_16, 12_16, 7_12 or 5_8", error);
    } else if (flag == "--threshold") {
      // Any integer in int range is passed on: the library judges the range.
      if (!parse_int(value, INT_MIN, INT_MAX, o.threshold))
        return bad_value(flag, value, "an integer, 0..255", error);
    } else if (flag == "--comparison") {
      if (!parse_choice<Comparison>(value, comparison_name, 2, o.comparison))
        return bad_value(flag, value, "strict or inclusive", error);
    } else if (flag == "--score") {
      if (!parse_choice<Score>(value, score_name, 3, o.score))
        return bad_value(flag, value, "threshold, sad or none", error);
    } else if (flag == "--nms") {
      if (!parse_choice<Nms>(value, nms_name, 3, o.nms))
        return bad_value(flag, value, "strict, asymmetric or none", error);
    } else if (flag == "--kernel") {
      if (value.empty()) return bad_value(flag, value, "a kernel name or auto", error);
      d.kernel = value;
    } else if (flag == "--threads") {
      if (!parse_int(value, 0, 4096, o.threads))
        return bad_value(flag, value, "an integer 0..4096, 0 = one per core", error);
    } else if (flag == "--format") {
      if (!parse_choice<OutputFormat>(value, format_name, 2, d.format))
        return bad_value(flag, value, "csv or json", error);
    } else if (flag == "--output") {
      if (value.empty()) return bad_value(flag, value, "a file name, or - for stdout", error);
      d.output_path = value == "-" ? "" : value;  // "-": stdout, as without the option
    } else if (flag == "--overlay") {
      // (not "-": stdout is the keypoints' place, and a PNG there would mix with them)
      if (value.empty() || value == "-") return bad_value(flag, value, "a .png file name", error);
      d.overlay_path = value;
    } else if (flag == "--repeat") {
      if (!parse_int(value, 1, 1000000, d.repeat))
        return bad_value(flag, value, "an integer 1..1000000", error);
    }
  }
  if (d.image_path.empty()) {
    error = "missing IMAGE";
    return false;
  }
  return true;
}

}  // namespace

const char* format_name(OutputFormat format) {
  return format == OutputFormat::csv ? "csv" : format == OutputFormat::json ? "json" : "";
}
const char* comparison_name(Comparison c) {
  return c == Comparison::strict ? "strict" : c == Comparison::inclusive ? "inclusive" : "";
}
const char* score_name(Score s) {
  switch (s) {
    case Score::threshold: return "threshold";
    case Score::sad: return "sad";
    case Score::none: return "none";
  }
  return "";
}
const char* nms_name(Nms n) {
  switch (n) {
    case Nms::strict: return "strict";
    case Nms::asymmetric: return "asymmetric";
    case Nms::none: return "none";
  }
  return "";
}

const char* usage_line() {
  return "usage: fastcorner detect IMAGE [--pattern 9_16|10_16|11_16|12_16|7_12|5_8] "
         "[--threshold T] [--comparison strict|inclusive] [--score threshold|sad|none] "
         "[--nms strict|asymmetric|none] [--kernel NAME] [--threads N] [--format csv|json] "
         "[--output FILE] [--overlay OUT.png] [--repeat N] [--quiet]\n"
         "       fastcorner kernels | --help | --version";
}

const char* help_text() {
  return "fastcorner: FAST corner detection (Rosten and Drummond) with exactly defined results.\n"
         "\n"
         "Commands:\n"
         "  detect IMAGE [options]  find the corners of IMAGE (binary PGM P5, PNG, JPEG, PPM P6,\n"
         "                          BMP; colour is converted to gray with BT.601 weights)\n"
         "  kernels                 list the kernels: compiled in, supported here, auto's choice\n"
         "  --help, --version\n"
         "\n"
         "Options of detect (defaults first):\n"
         "  --pattern 9_16|10_16|11_16|12_16|7_12|5_8   arc length n on an N-point circle\n"
         "  --threshold T                                 0..255 (strict), 1..255 (inclusive); 20\n"
         "  --comparison strict|inclusive                 I(x) > I(p)+T, or I(x) >= I(p)+T\n"
         "  --score threshold|sad|none                    none needs --nms none\n"
         "  --nms strict|asymmetric|none                  3x3 non-maximum suppression\n"
         "  --kernel NAME                                 auto (default) or a name from `kernels`\n"
         "  --threads N                                   1 (default); 0 = one per core\n"
         "  --format csv|json                             keypoints as CSV (x,y,score) or JSON\n"
         "  --output FILE                                 write the keypoints to FILE, not stdout (- is stdout)\n"
         "  --overlay OUT.png                             draw the keypoints on the image\n"
         "  --repeat N                                    detect N times, report the median time\n"
         "  --quiet                                       no summary line on stderr\n"
         "\n"
         "Exit status: 0 success, 1 failure (one line: fastcorner: FILE: reason), 2 usage error.\n"
         "Full reference: docs/cli.md; the detection contract: docs/SPEC.md.\n";
}

bool parse_arguments(int argc, char** argv, Arguments& out, std::string& error) {
  if (argc < 2) {
    error = "missing command";
    return false;
  }
  std::string command = argv[1];
  const bool help = command == "--help" || command == "-h" || command == "help";
  if (help || command == "--version" || command == "kernels") {
    if (argc > 2) {
      error = std::string("unexpected argument '") + argv[2] + "' after " + command;
      return false;
    }
    out.command = help ? Command::help : command == "kernels" ? Command::kernels : Command::version;
    return true;
  }
  if (command == "detect") {
    out.command = Command::detect;
    for (int i = 2; i < argc; ++i) {
      if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
        out.command = Command::help;
        return true;
      }
      if (std::strcmp(argv[i], "--") == 0) break;
      if (takes_value(argv[i])) ++i;  // `--kernel -h` names a kernel; parse_detect judges it
    }
    return parse_detect(argc, argv, 2, out.detect, error);
  }
  error = "unknown command '" + command + "'";
  return false;
}

}  // namespace fastcorner::cli
