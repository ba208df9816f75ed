#pragma once

#include <string>

#include "frontend/input_error.h"

namespace contextslam::frontend {

// The whole content of 'path'; gzip-compressed files are decompressed (zlib reads plain files
// unchanged). Errors: missing or unreadable file, corrupt compressed data.
Result<std::string> ReadWholeFile(const std::string& path);

// Writes 'content' to 'path' through a temporary file in the same folder that is renamed at the
// end, so that 'path' is either the old file or the whole new one, never a part. A path ending
// in ".gz" is gzip-compressed. Returns true, or the error.
Result<bool> WriteFileAtomically(const std::string& path, const std::string& content);

}  // namespace contextslam::frontend
