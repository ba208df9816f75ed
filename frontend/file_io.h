#pragma once

#include <cstdio>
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

  std::string path_, temporary_;
  void* gz_ = nullptr;  // gzFile, for ".gz" paths
  std::FILE* file_ = nullptr;
  bool ok_ = false, committed_ = false;
  int error_ = 0;
};

}  // namespace contextslam::frontend
