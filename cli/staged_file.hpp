// Output files that change all together or not at all, for the command-line program and
// the tools (never the library itself).
//
// A run that writes keypoints and an overlay must leave both old files as they were when
// either write fails. So each output is written in two steps: stage() puts the bytes in a
// temporary file beside the destination, and commit() renames that over it. The
// replacement keeps the old file's permission bits (and owner, where allowed), follows a
// symbolic link to the file it names, and is flushed to the disk before the rename.
//
// A destination that is not a regular file cannot be replaced: a terminal, a pipe, a
// device, or anything reached through /dev or /proc (/dev/stdout names the caller's
// stdout, which may be a file the shell has open). For those stage() keeps a copy of the
// bytes and commit() writes them there directly, so such a write can fail half-way; callers
// commit those before the renames.
#ifndef FASTCORNER_CLI_STAGED_FILE_HPP
#define FASTCORNER_CLI_STAGED_FILE_HPP

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace fastcorner::io {

class StagedFile {
 public:
  StagedFile() = default;
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile();  // removes a temporary file that was never committed

  // Prepares `path` to receive `size` bytes. False, with the reason in `error` and nothing
  // left on the disk, when the destination cannot be written (a directory, no such
  // directory, no permission, out of space). An existing file this process may not write is
  // refused, as opening it would be, although its directory would allow the rename.
  bool stage(const std::string& path, const void* bytes, std::size_t size,
             std::string& error) noexcept;
  // Whether commit() writes to the destination itself rather than renaming a finished file.
  bool direct() const noexcept { return direct_bytes_ != nullptr; }
  // Makes the staged bytes the destination's contents; a second call does nothing.
  bool commit(std::string& error) noexcept;

 private:
  std::string destination_;  // what commit() writes or renames over (a link's target)
  std::string temporary_;    // empty for a direct destination
  std::unique_ptr<std::uint8_t[]> direct_bytes_;  // a direct destination's bytes, until commit
  std::size_t direct_size_ = 0;
};

// Whether two paths name one file: the same inode where both exist, else the same name once
// symbolic links are followed and the directory resolved. The program refuses a run whose
// outputs would replace each other or the image it reads.
bool same_file(const std::string& a, const std::string& b) noexcept;

// Both steps at once: `path` holds the bytes afterwards or is as it was.
bool write_file_atomic(const std::string& path, const void* bytes, std::size_t size,
                       std::string& error) noexcept;

}  // namespace fastcorner::io

#endif  // FASTCORNER_CLI_STAGED_FILE_HPP
