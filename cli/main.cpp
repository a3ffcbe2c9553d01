// The fastcorner command-line program: `detect`, `kernels`, `--help`, `--version`.
//
// Failure discipline: every error is one line `fastcorner: FILE: reason` on stderr and exit
// 1 (usage errors: the reason, the usage line, exit 2). Output is produced only after
// detection succeeded: the keypoint text is rendered in memory and files are replaced
// atomically, so a failed run never leaves something that looks like a result. No
// exception leaves main.
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "fastcorner/fastcorner.hpp"
#include "image_io.hpp"
#include "output_formats.hpp"
#include "overlay.hpp"

namespace fastcorner::cli {

namespace {

constexpr int kExitSuccess = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// The text with control bytes written as \n, \t or \xNN, so that a file name holding a
// newline cannot split the one-line message.
std::string printable(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if (c >= 0x20 && c != 0x7f) {
      out += static_cast<char>(c);
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
      out += escaped;
    }
  }
  return out;
}

int fail(const std::string& file, const std::string& reason) {
  std::fprintf(stderr, "fastcorner: %s: %s\n", printable(file).c_str(), printable(reason).c_str());
  return kExitFailure;
}

int usage_error(const std::string& reason) {
  std::fprintf(stderr, "fastcorner: %s\n%s\n", printable(reason).c_str(), usage_line());
  return kExitUsage;
}

// Writes all of `text` to stdout and checks that it arrived (a closed pipe or a full disk
// is a failure, not a silent success).
bool write_stdout(const std::string& text) {
  errno = 0;
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) return false;
  return std::fflush(stdout) == 0 && !std::ferror(stdout);
}
std::string stdout_failure() {
  return errno != 0 ? std::string("write failed: ") + std::strerror(errno) : std::string("write failed");
}

int run_kernels() {
  const DispatchInfo dispatch = dispatch_info();
  std::string table = "kernel          compiled  supported  auto  description\n";
  for (std::size_t i = 0; i < kernel_count(); ++i) {
    const KernelInfo k = kernel_info(i);
    char line[256];
    std::snprintf(line, sizeof line, "%-15s %-9s %-10s %-5s %s\n", k.name, k.compiled ? "yes" : "no",
                  k.supported ? "yes" : "no", k.active ? "*" : "", k.description);
    table += line;
  }
  table += std::string("auto picks: ") + dispatch.active_kernel + " (" + dispatch.basis + ")\n";
  if (dispatch.requested[0] != '\0') {
    table += std::string("FASTCORNER_KERNEL=") + dispatch.requested + ": " +
             (dispatch.fallback_reason[0] != '\0' ? std::string("not honoured: ") + dispatch.fallback_reason
                                                  : std::string("honoured")) +
             "\n";
  }
  if (!write_stdout(table)) return fail("<stdout>", stdout_failure());
  return kExitSuccess;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

int run_detect(DetectArguments& a) {
  a.options.kernel = a.kernel.c_str();

  // Outputs that would replace each other or the image itself: the run would succeed and
  // lose one of them.
  if (!a.output_path.empty() && !a.overlay_path.empty() && io::same_file(a.output_path, a.overlay_path))
    return usage_error("--output and --overlay name the same file '" + a.output_path + "'");
  for (const std::string* output : {&a.output_path, &a.overlay_path}) {
    if (!output->empty() && io::same_file(*output, a.image_path))
      return usage_error(std::string(output == &a.output_path ? "--output" : "--overlay") + " '" + *output +
                         "' is the input image");
  }

  io::GrayImage image;
  std::string error;
  if (!io::load_gray(a.image_path, image, error)) return fail(a.image_path, error);
  if (!a.overlay_path.empty() && !io::png_writable(image.width, image.height, 3, error))
    return fail(a.overlay_path, error);  // before the detection and the drawing

  Detector detector;
  std::vector<Keypoint> keypoints;
  std::vector<double> milliseconds;
  milliseconds.reserve(static_cast<std::size_t>(a.repeat));
  Result result;
  for (int run = 0; run < a.repeat; ++run) {
    const auto start = std::chrono::steady_clock::now();
    result = detector.detect(image.view(), a.options, keypoints);
    const auto stop = std::chrono::steady_clock::now();
    if (!result.ok()) {
      std::string reason = status_name(result.status);
      if (result.message[0] != '\0') reason += std::string(": ") + result.message;
      if (result.status == Status::unknown_kernel || result.status == Status::kernel_unavailable)
        reason = "kernel '" + a.kernel + "': " + reason;
      return fail(a.image_path, reason);
    }
    milliseconds.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }

  const std::string text = a.format == OutputFormat::json
                               ? render_json(a, image.width, image.height, result.kernel, keypoints)
                               : render_csv(keypoints);

  // Every output is staged before any is written, and the files are replaced only once
  // everything else has arrived, so a run that fails leaves every old output as it was.
  io::StagedFile overlay, output;
  if (!a.overlay_path.empty()) {
    std::unique_ptr<std::uint8_t[]> rgb = draw_overlay(image.view(), keypoints);
    if (!rgb) return fail(a.overlay_path, "out of memory drawing the overlay");
    if (!io::stage_png_rgb(overlay, a.overlay_path, rgb.get(), image.width, image.height, error))
      return fail(a.overlay_path, error);
  }
  if (!a.output_path.empty() && !output.stage(a.output_path, text.data(), text.size(), error))
    return fail(a.output_path, error);
  // Direct writes first (a pipe, a device, then stdout): they can fail half-way. stdout
  // last of them, so that a failed device write leaves no keypoints there to be read as the
  // run's result.
  if (output.direct() && !output.commit(error)) return fail(a.output_path, error);
  if (overlay.direct() && !overlay.commit(error)) return fail(a.overlay_path, error);
  if (a.output_path.empty() && !write_stdout(text)) return fail("<stdout>", stdout_failure());
  if (!output.commit(error)) return fail(a.output_path, error);
  if (!overlay.commit(error)) return fail(a.overlay_path, error);

  if (!a.quiet) {
    // The library never prints; the program says when the variable was not honoured.
    const DispatchInfo dispatch = dispatch_info();
    if (dispatch.fallback_reason[0] != '\0' && a.kernel == "auto")
      std::fprintf(stderr, "fastcorner: FASTCORNER_KERNEL=%s not honoured: %s\n",
                   printable(dispatch.requested).c_str(), dispatch.fallback_reason);
    const double ms = median(milliseconds);
    if (a.repeat > 1)
      std::fprintf(stderr, "fastcorner: %zu corners in %.3f ms (median of %d runs, kernel %s, %dx%d)\n",
                   keypoints.size(), ms, a.repeat, result.kernel, image.width, image.height);
    else
      std::fprintf(stderr, "fastcorner: %zu corners in %.3f ms (kernel %s, %dx%d)\n", keypoints.size(),
                   ms, result.kernel, image.width, image.height);
  }
  return kExitSuccess;
}

int run(int argc, char** argv) {
  Arguments arguments;
  std::string error;
  if (!parse_arguments(argc, argv, arguments, error)) return usage_error(error);
  switch (arguments.command) {
    case Command::help:
      if (!write_stdout(std::string(usage_line()) + "\n\n" + help_text()))
        return fail("<stdout>", stdout_failure());
      return kExitSuccess;
    case Command::version:
      if (!write_stdout(std::string("fastcorner ") + version() + "\n")) return fail("<stdout>", stdout_failure());
      return kExitSuccess;
    case Command::kernels: return run_kernels();
    case Command::detect: return run_detect(arguments.detect);
  }
  return kExitFailure;
}

}  // namespace

}  // namespace fastcorner::cli

int main(int argc, char** argv) {
  // A closed pipe is a write error to report (exit 1 and one line), not a silent death.
  std::signal(SIGPIPE, SIG_IGN);
  try {
    return fastcorner::cli::run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "fastcorner: out of memory\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fastcorner: internal error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "fastcorner: internal error\n");
  }
  return 1;
}
