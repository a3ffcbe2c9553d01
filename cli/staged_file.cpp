// StagedFile (staged_file.hpp): outputs replaced by rename, or written directly where there
// is nothing to replace.
#include "staged_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

namespace fastcorner::io {

namespace {

bool starts_with(const std::string& text, const char* prefix) {
  return text.compare(0, std::strlen(prefix), prefix) == 0;
}

// The open descriptor a name stands for (/dev/stdout, /dev/fd/3, /proc/self/fd/1), or -1.
// Writing to the descriptor itself keeps the shell's offset and append mode, which opening
// the name again would not.
int descriptor_named(const std::string& name) {
  if (name == "/dev/stdout") return 1;
  if (name == "/dev/stderr") return 2;
  std::string digits;
  if (starts_with(name, "/dev/fd/")) digits = name.substr(8);
  else if (starts_with(name, "/proc/self/fd/")) digits = name.substr(14);
  if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::atoi(digits.c_str());
}

// Names whose file is not a file to replace: the process's own descriptors and anything in
// /proc (a rename there would replace a link, not the file the caller has open).
bool is_special_name(const std::string& name) {
  return descriptor_named(name) >= 0 || starts_with(name, "/dev/fd/") || starts_with(name, "/proc/");
}

// Follows `path` through symbolic links to the name a rename must replace; `special` is
// set when the chain passes through a special name. A missing or unreadable link ends the
// walk where it is.
std::string final_name(const std::string& path, bool& special) {
  std::string name = path;
  special = is_special_name(name);
  for (int hops = 0; !special && hops < 40; ++hops) {
    struct stat link;
    if (::lstat(name.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) break;
    char target[PATH_MAX];
    const ssize_t length = ::readlink(name.c_str(), target, sizeof target - 1);
    if (length <= 0) break;
    std::string next(target, static_cast<std::size_t>(length));
    if (next[0] != '/') {
      const std::size_t slash = name.rfind('/');
      if (slash != std::string::npos) next = name.substr(0, slash + 1) + next;
    }
    name = next;
    special = is_special_name(name);
  }
  return name;
}

bool write_all(int fd, const std::uint8_t* bytes, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, bytes, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::string write_failed(int err) { return std::string("write failed: ") + std::strerror(err); }

// The name a rename of `path` would replace, with its directory made absolute and free of
// links ("." and ".." resolved); the name as followed when the directory does not exist.
std::string resolved_name(const std::string& path) {
  bool special = false;
  const std::string name = final_name(path, special);
  const std::size_t slash = name.rfind('/');
  const std::string directory = slash == std::string::npos ? "." : slash == 0 ? "/" : name.substr(0, slash);
  const std::string last = slash == std::string::npos ? name : name.substr(slash + 1);
  char resolved[PATH_MAX];
  if (::realpath(directory.c_str(), resolved) == nullptr) return name;
  return std::string(resolved) + "/" + last;
}

}  // namespace

StagedFile::~StagedFile() {
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
}

bool StagedFile::stage(const std::string& path, const void* bytes, std::size_t size,
                       std::string& error) noexcept {
  if (!temporary_.empty()) ::unlink(temporary_.c_str());
  temporary_.clear();
  direct_bytes_.reset();
  const auto* data = static_cast<const std::uint8_t*>(bytes);
  if (path.empty()) {
    error = "no file name";
    return false;
  }
  bool special = false;
  const std::string name = final_name(path, special);
  struct stat info;
  const bool exists = ::stat(name.c_str(), &info) == 0;
  if (exists && S_ISDIR(info.st_mode)) {
    error = "is a directory";
    return false;
  }
  if (exists && S_ISREG(info.st_mode) && ::faccessat(AT_FDCWD, name.c_str(), W_OK, AT_EACCESS) != 0) {
    error = std::string("cannot replace the file: ") + std::strerror(errno);
    return false;
  }
  if (special || (exists && !S_ISREG(info.st_mode))) {
    direct_bytes_.reset(new (std::nothrow) std::uint8_t[size ? size : 1]);
    if (!direct_bytes_) {
      error = "out of memory";
      return false;
    }
    if (size) std::memcpy(direct_bytes_.get(), data, size);
    direct_size_ = size;
    destination_ = name;
    return true;
  }
  // A short name of its own in the destination's directory: the destination's name plus a
  // suffix could pass NAME_MAX where the destination's does not.
  const std::size_t slash = name.rfind('/');
  std::string temporary = (slash == std::string::npos ? std::string() : name.substr(0, slash + 1)) +
                          ".fastcorner-XXXXXX";
  const int fd = ::mkstemp(&temporary[0]);
  if (fd < 0) {
    const int err = errno;
    error = std::string("cannot create the file: ") +
            (err == ENOENT || err == ENOTDIR ? "no such directory" : std::strerror(err));
    return false;
  }
  if (exists) {
    // The replacement keeps what the old file had: its mode, and its owner where this
    // process may give it (root; otherwise the owner is this user's, as the file may be).
    ::fchmod(fd, info.st_mode & 07777);
    if (info.st_uid != ::geteuid() || info.st_gid != ::getegid()) {
      const int refused = ::fchown(fd, info.st_uid, info.st_gid);  // then the file stays ours
      (void)refused;
    }
  } else {
    // mkstemp creates 0600; give the file the mode a plain open() would.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
  }
  bool ok = write_all(fd, data, size) && ::fsync(fd) == 0;
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    ::unlink(temporary.c_str());
    error = write_failed(err);
    return false;
  }
  destination_ = name;
  temporary_ = temporary;
  return true;
}

bool StagedFile::commit(std::string& error) noexcept {
  if (direct()) {
    const std::unique_ptr<std::uint8_t[]> bytes = std::move(direct_bytes_);  // committed once
    const std::uint8_t* data = bytes.get();
    const std::size_t size = direct_size_;
    int fd = descriptor_named(destination_);
    const bool own = fd < 0;
    if (own) fd = ::open(destination_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
      const int err = errno;
      error = err == ENOENT ? "no such file or directory" : std::string("cannot open: ") + std::strerror(err);
      return false;
    }
    bool ok = write_all(fd, data, size);
    int err = errno;
    if (own && ::close(fd) != 0 && ok) {
      ok = false;
      err = errno;
    }
    if (!ok) error = write_failed(err);
    return ok;
  }
  if (temporary_.empty()) return true;  // nothing staged, or committed already
  const std::string temporary = temporary_;
  temporary_.clear();
  if (::rename(temporary.c_str(), destination_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    error = write_failed(err);
    return false;
  }
  return true;
}

bool same_file(const std::string& a, const std::string& b) noexcept {
  struct stat first, second;
  if (::stat(a.c_str(), &first) == 0 && ::stat(b.c_str(), &second) == 0)
    return first.st_dev == second.st_dev && first.st_ino == second.st_ino;
  try {
    return resolved_name(a) == resolved_name(b);
  } catch (...) {  // out of memory for the names: not known to be one file
    return false;
  }
}

bool write_file_atomic(const std::string& path, const void* bytes, std::size_t size,
                       std::string& error) noexcept {
  StagedFile file;
  return file.stage(path, bytes, size, error) && file.commit(error);
}

}  // namespace fastcorner::io
