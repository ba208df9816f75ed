#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "frontend/input_error.h"

namespace contextslam::frontend {

// The whole content of 'path'; gzip-compressed files are decompressed (zlib reads plain files
// unchanged). Errors: missing or unreadable file, corrupt compressed data.
Result<std::string> ReadWholeFile(const std::string& path);

// Writes 'content' to 'path' through a temporary file in the same folder that is renamed at the
// end, so that 'path' is either the old file or the whole new one, never a part. A path ending
// in ".gz" is gzip-compressed. Returns true, or the error.
Result<bool> WriteFileAtomically(const std::string& path, const std::string& content);

// The same for content written in pieces, so that a large file need not be held whole: Write()
// appends to the temporary file, Commit() renames it into place. Destroyed without Commit(), it
// leaves nothing.
// Checks, before a run, that it will be able to write into the folder 'dir' (or create it: a
// missing folder is left for the run to create, so that a failed run leaves nothing), and
// removes the temporary files that writers killed before they finished (kill -9) left in it.
// The error carries the system's reason (permission denied, read-only file system ...).
std::optional<InputError> PrepareOutputFolder(const std::string& dir);

// Removes the temporary files of every writer still open when SIGINT or SIGTERM arrives, then
// ends the process with 130 or 143, as a shell reports those signals; and lets a write past a
// file-size limit fail (EFBIG) rather than kill the process. Installed once by main().
void RemoveTemporariesOnSignal();

class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Appends 'piece'; false once a write has failed (Commit() then reports it).
  bool Write(std::string_view piece);
  // Closes and renames into place; returns true, or the error.
  Result<bool> Commit();

 private:
  void Close();
  void Fail();  // a write or close failed: keeps the first errno

  std::string path_, temporary_;
  void* gz_ = nullptr;  // gzFile, for ".gz" paths
  std::FILE* file_ = nullptr;
  bool ok_ = false, committed_ = false;
  int error_ = 0;
  int slot_ = -1;  // where the signal handler finds the temporary file
};

}  // namespace contextslam::frontend
