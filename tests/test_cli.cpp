// Runs the built `fastcorner` program (posix_spawn, stdout and stderr redirected to files)
// on hostile inputs and bad options, checking exit status, the one-line message (file name
// and reason) and that no keypoints reach stdout; and on real photographs, checking CSV,
// JSON, --output, --overlay, --repeat and `kernels`. Cross builds run the program under
// the same emulator as the tests (FASTCORNER_CLI_EMULATOR, words separated by '|').
#include <dirent.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fastcorner/fastcorner.hpp"
#include "image_io.hpp"
#include "spec/spec_support.hpp"

extern char** environ;

namespace {

const std::string kData = FASTCORNER_DATA_DIR;
const std::string kPhoto = kData + "/camera.png";

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

bool file_exists(const std::string& p) { return access(p.c_str(), F_OK) == 0; }

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

struct Outcome {
  int status = -1;  // exit status, or -1 if it did not exit normally (a crash)
  int signal = 0;    // the signal that ended it, if one did
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/fastcorner_cli_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    if (DIR* d = opendir(dir_.c_str())) {
      while (dirent* e = readdir(d)) {
        std::string name = e->d_name;
        if (name != "." && name != "..") std::remove(path(name).c_str());
      }
      closedir(d);
    }
    rmdir(dir_.c_str());
  }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
    return path(name);
  }

  // Runs `fastcorner args...` with stdin from /dev/null. posix_spawnp: the emulator is named
  // without a path (qemu-aarch64) and found on PATH.
  Outcome run(const std::vector<std::string>& args, bool closed_stdout = false) const {
    std::vector<std::string> words = split(FASTCORNER_CLI_EMULATOR, '|');
    words.push_back(FASTCORNER_CLI_PATH);
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(&w[0]);
    argv.push_back(nullptr);

    const std::string out_path = path(".stdout"), err_path = path(".stderr");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    // closed_stdout: a pipe whose reading end is closed, and SIGPIPE at its default, as in
    // `fastcorner ... | head -1` once head has gone
    int pipe_ends[2] = {-1, -1};
    if (closed_stdout) {
      if (pipe(pipe_ends) != 0) {
        ADD_FAILURE() << "pipe";
        return Outcome{};
      }
      close(pipe_ends[0]);
      posix_spawn_file_actions_adddup2(&actions, pipe_ends[1], 1);
    } else {
      posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t pipe_signal;
    sigemptyset(&pipe_signal);
    sigaddset(&pipe_signal, SIGPIPE);
    posix_spawnattr_setsigdefault(&attributes, &pipe_signal);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
    posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    Outcome result;
    pid_t pid = 0;
    int spawn_error = posix_spawnp(&pid, argv[0], &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    if (closed_stdout) close(pipe_ends[1]);
    if (spawn_error != 0) {
      ADD_FAILURE() << "cannot start " << argv[0] << ": " << spawn_error;
      return result;
    }
    int wait_status = 0;
    while (waitpid(pid, &wait_status, 0) < 0) {
    }
    if (WIFEXITED(wait_status)) result.status = WEXITSTATUS(wait_status);
    if (WIFSIGNALED(wait_status)) result.signal = WTERMSIG(wait_status);
    result.out = read_file(out_path);
    result.err = read_file(err_path);
    std::remove(out_path.c_str());
    std::remove(err_path.c_str());
    return result;
  }

  // A failure: `status`, nothing on stdout, and one stderr line naming `file` and `reason`.
  void expect_failure(const Outcome& r, int status, const std::string& file, const std::string& reason) const {
    EXPECT_EQ(r.status, status) << r.err;
    EXPECT_EQ(r.out, "") << "stdout must carry no keypoints on failure";
    if (!file.empty()) EXPECT_NE(r.err.find(file), std::string::npos) << "stderr: " << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << "stderr: " << r.err;
    EXPECT_EQ(r.err.compare(0, 12, "fastcorner: "), 0) << r.err;
    if (status == 1) EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }

  void expect_usage_error(const std::vector<std::string>& args, const std::string& reason) const {
    Outcome r = run(args);
    expect_failure(r, 2, "", reason);
    EXPECT_NE(r.err.find("usage: fastcorner detect IMAGE"), std::string::npos) << r.err;
  }

  std::string dir_;
};

// The keypoint rows of CSV text, checked for form; fails the test on a malformed line.
std::vector<fastcorner::Keypoint> parse_csv(const std::string& csv) {
  std::vector<fastcorner::Keypoint> keypoints;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,score");
  while (std::getline(in, line)) {
    fastcorner::Keypoint k{};
    char tail = 0;
    if (std::sscanf(line.c_str(), "%d,%d,%d%c", &k.x, &k.y, &k.score, &tail) != 3) {
      ADD_FAILURE() << "malformed CSV line: " << line;
      break;
    }
    keypoints.push_back(k);
  }
  return keypoints;
}

// ---- hostile files: exit 1, "fastcorner: FILE: reason" --------------------------------

TEST_F(Cli, MissingFile) {
  std::string file = path("no_such_image.png");
  expect_failure(run({"detect", file}), 1, file, "file not found");
}

TEST_F(Cli, Directory) { expect_failure(run({"detect", dir_}), 1, dir_, "is a directory"); }

TEST_F(Cli, EmptyFile) {
  std::string file = write("empty.pgm", "");
  expect_failure(run({"detect", file}), 1, file, "empty file");
}

TEST_F(Cli, TruncatedPgm) {
  std::string file = write("cut.pgm", "P5\n64 64\n255\n" + std::string(1000, 'x'));
  expect_failure(run({"detect", file}), 1, file, "truncated PGM");
}

TEST_F(Cli, TruncatedPng) {
  std::string png = read_file(kPhoto);
  std::string file = write("cut.png", png.substr(0, png.size() / 2));
  expect_failure(run({"detect", file}), 1, file, "truncated or corrupt PNG");
}

TEST_F(Cli, CorruptPng) {
  std::string png = read_file(kPhoto);
  std::string file = write("junk.png", png.substr(0, 8) + std::string(4096, '\x37'));
  expect_failure(run({"detect", file}), 1, file, "truncated or corrupt PNG");
}

TEST_F(Cli, WrongMagic) {
  std::string file = write("notes.png", "these are not pixels\n");
  expect_failure(run({"detect", file}), 1, file, "wrong magic");
}

TEST_F(Cli, HugeDimensions) {
  std::string file = write("huge.pgm", "P5\n100000 100000\n255\n" + std::string(64, '\0'));
  expect_failure(run({"detect", file}), 1, file, "too large");
}

TEST_F(Cli, SixteenBitPgm) {
  std::string file = write("deep.pgm", "P5 2 2 65535\n" + std::string(8, '\0'));
  expect_failure(run({"detect", file}), 1, file, "16-bit PGM");
}

TEST_F(Cli, FailureLeavesAnExistingOutputUntouched) {
  std::string out = write("old.csv", "old\n");
  std::string file = path("missing.pgm");
  expect_failure(run({"detect", file, "--output", out, "--overlay", path("o.png")}), 1, file,
                 "file not found");
  EXPECT_EQ(read_file(out), "old\n");
  EXPECT_FALSE(file_exists(path("o.png")));
}

TEST_F(Cli, UnwritableOutput) {
  std::string out = path("no_dir/corners.csv");
  expect_failure(run({"detect", kPhoto, "--output", out}), 1, out, "cannot create");
}

// A run whose keypoints cannot be written leaves the overlay as it was: every output is
// staged before any replaces a file (the overlay used to be renamed into place first).
TEST_F(Cli, FailedOutputLeavesTheOverlayUntouched) {
  const std::string overlay = write("old.png", "old overlay");
  if (file_exists("/dev/full")) {
    expect_failure(run({"detect", kPhoto, "--overlay", overlay, "--output", "/dev/full"}), 1, "/dev/full",
                   "write failed: No space left on device");
    EXPECT_EQ(read_file(overlay), "old overlay");
  }
  const std::string out = path("no_dir/corners.csv"), fresh = path("new.png");
  expect_failure(run({"detect", kPhoto, "--overlay", fresh, "--output", out}), 1, out, "no such directory");
  EXPECT_FALSE(file_exists(fresh));
  EXPECT_EQ(read_file(overlay), "old overlay");
}

// Outputs that would replace each other or the image: a usage error before anything is
// read or written (both runs exited 0, with the keypoints or the image lost).
TEST_F(Cli, OutputsThatNameOneFileAreRefused) {
  const std::string old_output = write("same.out", "old");
  expect_usage_error({"detect", kPhoto, "--output", old_output, "--overlay", old_output},
                     "--output and --overlay name the same file");
  EXPECT_EQ(read_file(old_output), "old");
  // not yet there, through another spelling of the directory and through a link
  const std::string fresh = path("fresh.out"), link = path("link.out");
  expect_usage_error({"detect", kPhoto, "--output", fresh, "--overlay", dir_ + "/./fresh.out"},
                     "name the same file");
  ASSERT_EQ(symlink("fresh.out", link.c_str()), 0);
  expect_usage_error({"detect", kPhoto, "--output", link, "--overlay", fresh}, "name the same file");
  EXPECT_FALSE(file_exists(fresh));

  const std::string image = write("in.pgm", read_file(kData + "/graf1.png"));
  const std::string before = read_file(image);
  expect_usage_error({"detect", image, "--output", image}, "--output '" + image + "' is the input image");
  expect_usage_error({"detect", image, "--overlay", image}, "--overlay '" + image + "' is the input image");
  const std::string hard_link = path("hard.pgm");
  ASSERT_EQ(::link(image.c_str(), hard_link.c_str()), 0);
  expect_usage_error({"detect", image, "--output", hard_link}, "is the input image");
  EXPECT_EQ(read_file(image), before);
}

// A device write that fails leaves no keypoints on stdout: they were printed in full before
// the overlay's write to /dev/full failed, and read as the run's result.
TEST_F(Cli, FailedDeviceWriteLeavesStdoutEmpty) {
  if (!file_exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  expect_failure(run({"detect", kPhoto, "--overlay", "/dev/full"}), 1, "/dev/full", "write failed");
}

// /dev/stdout names the program's stdout, here a file the caller opened: the keypoints go
// there, through the descriptor (they once went to a temporary renamed over /dev/stdout, or
// nowhere), and a link to it is followed the same way and left a link.
TEST_F(Cli, OutputToDevStdoutReachesTheCallersFile) {
  if (!file_exists("/dev/stdout")) GTEST_SKIP() << "no /dev/stdout here";
  const Outcome plain = run({"detect", kPhoto, "--quiet"});
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Outcome direct = run({"detect", kPhoto, "--quiet", "--output", "/dev/stdout"});
  EXPECT_EQ(direct.status, 0) << direct.err;
  EXPECT_EQ(direct.out, plain.out);
  const std::string link = path("to_stdout");
  ASSERT_EQ(symlink("/proc/self/fd/1", link.c_str()), 0);
  const Outcome linked = run({"detect", kPhoto, "--quiet", "--output", link});
  EXPECT_EQ(linked.status, 0) << linked.err;
  EXPECT_EQ(linked.out, plain.out);
  struct stat info;
  ASSERT_EQ(lstat(link.c_str(), &info), 0);
  EXPECT_TRUE(S_ISLNK(info.st_mode));
}

// A reader that has gone (`| head -1`) is a write error: exit 1 and one line, not death by
// SIGPIPE with nothing said.
TEST_F(Cli, ClosedPipeIsAWriteError) {
  const Outcome r = run({"detect", kPhoto, "--quiet"}, true);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("fastcorner: <stdout>: write failed: Broken pipe"), std::string::npos) << r.err;
}

// A file name with a newline in it cannot split the one-line message.
TEST_F(Cli, MessagesStayOnOneLine) {
  const std::string file = path("no\nsuch\x01.png");
  expect_failure(run({"detect", file}), 1, path("no\\nsuch\\x01.png"), "file not found");
}

// ---- options: usage errors exit 2, library-range errors exit 1 -------------------------

TEST_F(Cli, UsageErrors) {
  expect_usage_error({}, "missing command");
  expect_usage_error({"frobnicate"}, "unknown command 'frobnicate'");
  expect_usage_error({"detect"}, "missing IMAGE");
  expect_usage_error({"detect", kPhoto, "--bogus"}, "unknown option '--bogus'");
  expect_usage_error({"detect", kPhoto, "-x"}, "unknown option '-x'");
  expect_usage_error({"detect", kPhoto, kPhoto}, "unexpected extra argument");
  expect_usage_error({"detect", kPhoto, "--threshold"}, "--threshold needs a value");
  expect_usage_error({"detect", kPhoto, "--threshold", "abc"}, "invalid value 'abc' for --threshold");
  expect_usage_error({"detect", kPhoto, "--threshold=12x"}, "invalid value '12x' for --threshold");
  expect_usage_error({"detect", kPhoto, "--pattern", "8_16"}, "invalid value '8_16' for --pattern");
  expect_usage_error({"detect", kPhoto, "--comparison", "loose"}, "for --comparison");
  expect_usage_error({"detect", kPhoto, "--score", "max"}, "for --score");
  expect_usage_error({"detect", kPhoto, "--nms", "soft"}, "for --nms");
  expect_usage_error({"detect", kPhoto, "--format", "xml"}, "for --format");
  expect_usage_error({"detect", kPhoto, "--repeat", "0"}, "for --repeat");
  expect_usage_error({"detect", kPhoto, "--threads", "-1"}, "for --threads");
  expect_usage_error({"detect", kPhoto, "--threads", "5000"}, "expected an integer 0..4096");
  expect_usage_error({"detect", kPhoto, "--threshold", "99999999999"}, "for --threshold");  // not an int
  expect_usage_error({"kernels", "extra"}, "unexpected argument");
  expect_usage_error({"--version", "bogus"}, "unexpected argument 'bogus' after --version");
  expect_usage_error({"--help", "--bogus"}, "unexpected argument '--bogus' after --help");
  expect_usage_error({"detect", kPhoto, "--repeat", "1000001"}, "expected an integer 1..1000000");
  expect_usage_error({"detect", kPhoto, "--output", "--"}, "--output needs a value, not the option '--'");
  // an option where a value belongs is a forgotten value (it made a file named --quiet)
  expect_usage_error({"detect", kPhoto, "--output", "--quiet"}, "--output needs a value, not the option '--quiet'");
  expect_usage_error({"detect", kPhoto, "--output", "--help"}, "--output needs a value");
  expect_usage_error({"detect", kPhoto, "--threshold", " 20"}, "invalid value ' 20' for --threshold");
  expect_usage_error({"detect", kPhoto, "--threads", "+2"}, "invalid value '+2' for --threads");
  expect_usage_error({"detect", "", kPhoto}, "empty IMAGE argument");
  expect_usage_error({"detect", "--", ""}, "empty IMAGE argument");
}

// `--output -` is stdout, as without the option (it wrote a file named `-` in the working
// directory); `--overlay -` is refused, since a PNG on stdout would mix with the keypoints.
TEST_F(Cli, OutputDashIsStdout) {
  std::remove("-");
  const Outcome plain = run({"detect", kPhoto, "--quiet"});
  const Outcome dash = run({"detect", kPhoto, "--quiet", "--output", "-"});
  ASSERT_EQ(plain.status, 0);
  EXPECT_EQ(dash.status, 0) << dash.err;
  EXPECT_EQ(dash.out, plain.out);
  EXPECT_EQ(dash.out.compare(0, 10, "x,y,score\n"), 0);
  EXPECT_NE(access("-", F_OK), 0) << "a file named - was written";
  std::remove("-");
  expect_usage_error({"detect", kPhoto, "--overlay", "-"}, "invalid value '-' for --overlay");
}

// -h after an option that takes a value is that value (a kernel named -h), not a call for help.
TEST_F(Cli, HelpIsNotAnOptionsValue) {
  expect_failure(run({"detect", kPhoto, "--kernel", "-h"}), 1, kPhoto, "kernel '-h'");
  const Outcome help = run({"detect", kPhoto, "--kernel", "scalar", "-h"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: fastcorner detect IMAGE"), std::string::npos);
}

TEST_F(Cli, LibraryRejectsOptionValues) {
  expect_failure(run({"detect", kPhoto, "--threshold", "256"}), 1, kPhoto, "threshold");
  expect_failure(run({"detect", kPhoto, "--threshold", "-1"}), 1, kPhoto, "threshold");
  expect_failure(run({"detect", kPhoto, "--threshold", "2000000"}), 1, kPhoto, "threshold");  // an int
  expect_failure(run({"detect", kPhoto, "--comparison", "inclusive", "--threshold", "0"}), 1, kPhoto,
                 "threshold");
  expect_failure(run({"detect", kPhoto, "--score", "none"}), 1, kPhoto, "none");
  expect_failure(run({"detect", kPhoto, "--kernel", "no-such-kernel"}), 1, kPhoto, "no-such-kernel");
}

// ---- success -----------------------------------------------------------------------------

TEST_F(Cli, CsvEqualsTheLibrary) {
  Outcome r = run({"detect", kPhoto, "--threshold", "30"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<fastcorner::Keypoint> cli = parse_csv(r.out);
  ASSERT_GT(cli.size(), 100u);

  fastcorner::io::GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(kPhoto, image, error)) << error;
  fastcorner::Options options;
  options.threshold = 30;
  std::vector<fastcorner::Keypoint> expected;
  fastcorner::Detector detector;
  ASSERT_TRUE(detector.detect(image.view(), options, expected).ok());
  ASSERT_EQ(cli.size(), expected.size());
  for (std::size_t i = 0; i < cli.size(); ++i) {
    EXPECT_EQ(cli[i].x, expected[i].x) << i;
    EXPECT_EQ(cli[i].y, expected[i].y) << i;
    EXPECT_EQ(cli[i].score, expected[i].score) << i;
  }
  // The summary line: count, time, kernel, size.
  char summary[128];
  std::snprintf(summary, sizeof summary, "fastcorner: %zu corners in ", expected.size());
  EXPECT_EQ(r.err.compare(0, std::strlen(summary), summary), 0) << r.err;
  EXPECT_NE(r.err.find("512x512)"), std::string::npos) << r.err;
}

TEST_F(Cli, EveryOptionCombinationRunsWithTheReferenceKernel) {
  for (const char* pattern : {"9_16", "10_16", "11_16", "12_16", "7_12", "5_8"}) {
    Outcome r = run({"detect", kData + "/box_in_scene.png", "--pattern", pattern, "--comparison", "inclusive",
                 "--threshold", "25", "--score", "sad", "--nms", "asymmetric", "--kernel", "reference",
                 "--quiet"});
    ASSERT_EQ(r.status, 0) << pattern << ": " << r.err;
    EXPECT_EQ(r.err, "") << "--quiet";
    EXPECT_GT(parse_csv(r.out).size(), 0u) << pattern;
  }
}

TEST_F(Cli, JsonNamesTheKernelAndTheImage) {
  Outcome csv = run({"detect", kPhoto, "--quiet"});
  Outcome json = run({"detect", kPhoto, "--format", "json", "--kernel", "scalar", "--quiet"});
  ASSERT_EQ(json.status, 0) << json.err;
  const std::string& j = json.out;
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j[j.find_last_not_of(" \n")], '}');
  EXPECT_EQ(std::count(j.begin(), j.end(), '{'), std::count(j.begin(), j.end(), '}'));
  EXPECT_EQ(std::count(j.begin(), j.end(), '['), std::count(j.begin(), j.end(), ']'));
  EXPECT_NE(j.find("\"kernel\": \"scalar\""), std::string::npos);
  EXPECT_NE(j.find("\"width\": 512, \"height\": 512"), std::string::npos);
  EXPECT_NE(j.find("\"pattern\": \"9_16\""), std::string::npos);
  const std::size_t rows = parse_csv(csv.out).size();
  std::size_t objects = 0;
  for (std::size_t at = j.find("{\"x\": "); at != std::string::npos; at = j.find("{\"x\": ", at + 1)) ++objects;
  EXPECT_EQ(objects, rows);
  EXPECT_NE(j.find("\"count\": " + std::to_string(rows) + ","), std::string::npos);
  const fastcorner::DispatchInfo d = fastcorner::dispatch_info();  // this process has no variable set
  EXPECT_NE(j.find(std::string("\"dispatch\": {\"auto\": \"") + d.active_kernel + "\", \"basis\": "),
            std::string::npos) << j;
  // The kernel that ran, not the one asked for: auto runs the dispatcher's choice, and "hwy"
  // the Highway target it stands for (the name asked for passed the test that forced scalar)
  Outcome by_auto = run({"detect", kPhoto, "--format", "json", "--quiet"});
  ASSERT_EQ(by_auto.status, 0) << by_auto.err;
  EXPECT_NE(by_auto.out.find(std::string("\"kernel\": \"") + d.active_kernel + "\""), std::string::npos)
      << by_auto.out.substr(0, 400);
  if (spec::kernel_usable("hwy")) {
    Outcome by_hwy = run({"detect", kPhoto, "--format", "json", "--kernel", "hwy", "--quiet"});
    ASSERT_EQ(by_hwy.status, 0) << by_hwy.err;
    EXPECT_NE(by_hwy.out.find("\"kernel\": \"hwy-"), std::string::npos) << by_hwy.out.substr(0, 400);
  }
}

// A FASTCORNER_KERNEL that is not honoured is said in the JSON and on stderr (the output
// named only the kernel that ran: a review session).
TEST_F(Cli, JsonAndSummaryShowAnUnhonouredKernelVariable) {
  ASSERT_EQ(setenv("FASTCORNER_KERNEL", "no-such-kernel", 1), 0);
  const Outcome json = run({"detect", kPhoto, "--format", "json"});
  unsetenv("FASTCORNER_KERNEL");
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_NE(json.out.find("\"FASTCORNER_KERNEL\": \"no-such-kernel\", \"fallback_reason\": \"FASTCORNER_KERNEL "
                          "names no kernel; using the best supported one\"}"),
            std::string::npos) << json.out;
  EXPECT_NE(json.err.find("fastcorner: FASTCORNER_KERNEL=no-such-kernel not honoured: FASTCORNER_KERNEL names no kernel"),
            std::string::npos) << json.err;
}

// A file name is any bytes, JSON text is Unicode: UTF-8 in the name passes through, a byte
// that is not UTF-8 becomes U+FFFD (it was written as it was, and the document was invalid).
TEST_F(Cli, JsonNamesAFileWhoseNameIsNotUtf8) {
  fastcorner::io::GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(kPhoto, image, error)) << error;
  const std::string name = path("caf\xc3\xa9-\xff\xc3.pgm");  // "café-", a stray byte, a cut sequence
  ASSERT_TRUE(fastcorner::io::write_pgm(name, image.view(), error)) << error;
  Outcome json = run({"detect", name, "--format", "json", "--quiet"});
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_NE(json.out.find("caf\xc3\xa9-\\ufffd\\ufffd.pgm\""), std::string::npos) << json.out.substr(0, 200);
  EXPECT_EQ(json.out.find('\xff'), std::string::npos);
}

// Quotes, backslashes and control bytes in a file name are escaped in the JSON string.
TEST_F(Cli, JsonEscapesTheImagesName) {
  fastcorner::io::GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(kPhoto, image, error)) << error;
  const std::string name = path("a\"b\\c\td.pgm");
  ASSERT_TRUE(fastcorner::io::write_pgm(name, image.view(), error)) << error;
  Outcome json = run({"detect", name, "--format", "json", "--quiet"});
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_NE(json.out.find("a\\\"b\\\\c\\td.pgm\""), std::string::npos) << json.out.substr(0, 200);
}

TEST_F(Cli, OutputFileEqualsStdout) {
  for (const char* format : {"csv", "json"}) {
    Outcome to_stdout = run({"detect", kPhoto, "--format", format});
    std::string out = path(std::string("corners.") + format);
    Outcome to_file = run({"detect", kPhoto, "--format", format, "--output", out});
    ASSERT_EQ(to_stdout.status, 0) << to_stdout.err;
    ASSERT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_EQ(to_file.out, "") << format;
    EXPECT_EQ(read_file(out), to_stdout.out) << format;
  }
}

TEST_F(Cli, OverlayIsAValidPngOfTheImageSize) {
  std::string overlay = path("overlay.png");
  Outcome r = run({"detect", kData + "/coffee.png", "--overlay", overlay, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(overlay).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  fastcorner::io::GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(overlay, image, error)) << error;
  EXPECT_EQ(image.width, 600);
  EXPECT_EQ(image.height, 400);
  // Every corner's centre is drawn pure red, gray 76 by BT.601.
  const Outcome csv = run({"detect", kData + "/coffee.png", "--quiet"});
  const std::vector<fastcorner::Keypoint> corners = parse_csv(csv.out);
  ASSERT_GT(corners.size(), 100u);
  for (const fastcorner::Keypoint& k : corners)
    ASSERT_EQ(image.data()[k.y * image.width + k.x], 76) << k.x << "," << k.y;
}

TEST_F(Cli, RepeatPrintsKeypointsOnceAndTheMedian) {
  Outcome once = run({"detect", kPhoto});
  Outcome r = run({"detect", kPhoto, "--repeat", "5"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, once.out);
  EXPECT_NE(r.err.find("median of 5 runs"), std::string::npos) << r.err;
}

TEST_F(Cli, ReadsPgm) {
  fastcorner::io::GrayImage image;
  std::string error;
  ASSERT_TRUE(fastcorner::io::load_gray(kPhoto, image, error)) << error;
  std::string pgm = path("camera.pgm");
  ASSERT_TRUE(fastcorner::io::write_pgm(pgm, image.view(), error)) << error;
  Outcome from_png = run({"detect", kPhoto, "--nms", "none"});
  Outcome from_pgm = run({"detect", pgm, "--nms", "none"});
  ASSERT_EQ(from_pgm.status, 0) << from_pgm.err;
  EXPECT_EQ(from_pgm.out, from_png.out);
}

// The table's rows, in the registry's order, say what kernel_info() says: compiled,
// supported, and a `*` on the one auto runs (an empty column passed the test that looked only
// for the names: a review session).
TEST_F(Cli, KernelsListsEveryKernel) {
  Outcome r = run({"kernels"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream text(r.out);
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  ASSERT_GE(lines.size(), fastcorner::kernel_count() + 2) << r.out;
  EXPECT_EQ(lines[0].rfind("kernel ", 0), 0u) << lines[0];
  auto column = [](const std::string& line, std::size_t from, std::size_t width) {
    std::string c = line.size() > from ? line.substr(from, width) : "";
    while (!c.empty() && c.back() == ' ') c.pop_back();
    return c;
  };
  int starred = 0;
  for (std::size_t i = 0; i < fastcorner::kernel_count(); ++i) {
    const fastcorner::KernelInfo k = fastcorner::kernel_info(i);
    const std::string& line = lines[i + 1];
    SCOPED_TRACE(line);
    // printf("%-15s %-9s %-10s %-5s %s\n"): name, compiled, supported, auto, description
    EXPECT_EQ(column(line, 0, 15), k.name);
    EXPECT_EQ(column(line, 16, 9), k.compiled ? "yes" : "no");
    EXPECT_EQ(column(line, 26, 10), k.supported ? "yes" : "no");
    EXPECT_EQ(column(line, 37, 5), k.active ? "*" : "");
    EXPECT_EQ(line.size() > 43 ? line.substr(43) : "", k.description);
    starred += column(line, 37, 5) == "*";
    if (k.active) EXPECT_STREQ(k.name, fastcorner::dispatch_info().active_kernel);
  }
  EXPECT_EQ(starred, 1) << r.out;
  EXPECT_NE(r.out.find(std::string("auto picks: ") + fastcorner::dispatch_info().active_kernel),
            std::string::npos)
      << r.out;
}

TEST_F(Cli, HelpAndVersion) {
  Outcome help = run({"--help"});
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("usage: fastcorner detect IMAGE"), std::string::npos);
  EXPECT_NE(help.out.find("--overlay"), std::string::npos);
  Outcome version = run({"--version"});
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out, std::string("fastcorner ") + fastcorner::version() + "\n");
}

}  // namespace
