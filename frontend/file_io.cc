#include "frontend/file_io.h"

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <zlib.h>

namespace contextslam::frontend {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

constexpr const char* kTemporaryTag = ".tmp";

std::string TemporaryNameFor(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + kTemporaryTag + std::to_string(getpid()))).string();
}

// The process id in a name TemporaryNameFor made (".NAME.tmpPID"), or 0.
pid_t WriterOfTemporary(const std::string& name) {
  if (name.empty() || name[0] != '.') return 0;
  const std::size_t tag = name.rfind(kTemporaryTag);
  if (tag == std::string::npos || tag + 4 == name.size()) return 0;
  pid_t pid = 0;
  for (std::size_t i = tag + 4; i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || pid > 100000000) return 0;
    pid = pid * 10 + (name[i] - '0');
  }
  return pid;
}

// The temporary files of the writers open now, for the signal handler: fixed slots, so that the
// handler reads them without allocating or locking. A slot is claimed by exchanging its flag.
struct TemporarySlot {
  std::atomic<bool> used{false};
  char path[4096] = {};
};
std::array<TemporarySlot, 64> temporary_slots;

int RegisterTemporary(const std::string& path) {
  if (path.size() >= sizeof(TemporarySlot::path)) return -1;
  for (std::size_t i = 0; i < temporary_slots.size(); ++i) {
    TemporarySlot& slot = temporary_slots[i];
    if (slot.used.load()) continue;
    std::memcpy(slot.path, path.c_str(), path.size() + 1);
    bool expected = false;
    if (slot.used.compare_exchange_strong(expected, true)) return static_cast<int>(i);
  }
  return -1;  // more writers than slots: that file is only swept by the next run
}

void UnregisterTemporary(int slot) {
  if (slot >= 0) temporary_slots[static_cast<std::size_t>(slot)].used.store(false);
}

extern "C" void RemoveTemporariesAndExit(int signal_number) {
  for (TemporarySlot& slot : temporary_slots) {
    if (slot.used.load()) unlink(slot.path);
  }
  _exit(128 + signal_number);
}

// The size the content will have once read: a gzip file's last four bytes hold its uncompressed
// size modulo 2³² (ISIZE); a plain file is its own size. Reserving it avoids holding the content
// twice while a growing string reallocates.
std::size_t ExpectedContentSize(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return 0;
  unsigned char magic[2] = {0, 0};
  std::size_t size = 0;
  if (std::fread(magic, 1, 2, file) == 2 && magic[0] == 0x1f && magic[1] == 0x8b) {
    unsigned char isize[4];
    if (std::fseek(file, -4, SEEK_END) == 0 && std::fread(isize, 1, 4, file) == 4) {
      size = isize[0] | (isize[1] << 8) | (isize[2] << 16) | (static_cast<std::size_t>(isize[3]) << 24);
    }
  } else if (std::fseek(file, 0, SEEK_END) == 0) {
    const long end = std::ftell(file);
    size = end > 0 ? static_cast<std::size_t>(end) : 0;
  }
  std::fclose(file);
  return std::min<std::size_t>(size, std::size_t{1} << 32);
}

}  // namespace

std::optional<InputError> PrepareOutputFolder(const std::string& dir) {
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::absolute(dir, ec);
  if (ec) return InputError{dir, 0, "cannot use as the output folder: " + ec.message()};
  // A folder that does not exist yet is created when the run writes; its nearest existing
  // ancestor must let it be.
  std::filesystem::path existing = folder;
  while (!std::filesystem::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path()) {
    if (ec) return InputError{dir, 0, "cannot use as the output folder: " + ec.message()};
    existing = existing.parent_path();
  }
  if (!std::filesystem::is_directory(existing, ec)) {
    return InputError{dir, 0, existing == folder ? "is a file, not a folder" : existing.string() + " is not a folder"};
  }
  // Tried, not asked of access(): root passes every permission check but not a read-only or
  // virtual file system.
  const std::string probe = TemporaryNameFor((existing / "probe").string());
  if (mkdir(probe.c_str(), 0700) != 0) {
    return InputError{dir, 0, "cannot write into " + existing.string() + ": " + std::strerror(errno)};
  }
  rmdir(probe.c_str());
  if (existing != folder) return std::nullopt;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const pid_t writer = WriterOfTemporary(it->path().filename().string());
    // A writer that no longer runs was killed before it could remove its file.
    if (writer > 0 && writer != getpid() && kill(writer, 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      std::filesystem::remove(it->path(), ignored);
    }
  }
  return std::nullopt;
}

void RemoveTemporariesOnSignal() {
  struct sigaction action {};
  action.sa_handler = RemoveTemporariesAndExit;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // Past a file-size limit (ulimit -f) a write then fails with EFBIG, reported as a full disk's
  // ENOSPC is, instead of the signal killing the process with its temporaries left behind.
  signal(SIGXFSZ, SIG_IGN);
}

Result<std::string> ReadWholeFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return InputError{path, 0, ec ? "cannot open: " + ec.message() : std::string("no such file")};
  }
  if (std::filesystem::is_directory(path, ec)) return InputError{path, 0, "is a folder, not a file"};
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) return InputError{path, 0, std::string("cannot open: ") + std::strerror(errno)};
  gzbuffer(file, 1 << 17);
  std::string content;
  content.reserve(ExpectedContentSize(path));
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(file, buffer, sizeof buffer);
    if (n < 0) {
      int code = 0;
      std::string reason = gzerror(file, &code);
      gzclose(file);
      return InputError{path, 0, "read error: " + reason};
    }
    if (n == 0) break;
    content.append(buffer, static_cast<std::size_t>(n));
  }
  // gzread stops quietly at a truncated gzip stream; gzclose_r reports it.
  if (gzclose_r(file) != Z_OK) return InputError{path, 0, "compressed data is truncated or corrupt"};
  return content;
}

AtomicFileWriter::AtomicFileWriter(std::string path)
    : path_(std::move(path)), temporary_(TemporaryNameFor(path_)), slot_(RegisterTemporary(temporary_)) {
  if (EndsWith(path_, ".gz")) {
    gz_ = gzopen(temporary_.c_str(), "wb6");
    ok_ = gz_ != nullptr;
  } else {
    file_ = std::fopen(temporary_.c_str(), "wb");
    ok_ = file_ != nullptr;
  }
  if (!ok_) error_ = errno;
}

AtomicFileWriter::~AtomicFileWriter() {
  Close();
  if (!committed_) std::remove(temporary_.c_str());
  UnregisterTemporary(slot_);
}

void AtomicFileWriter::Close() {
  // A full disk often shows only here, when the buffered rest is written.
  if (gz_ != nullptr && gzclose(static_cast<gzFile>(gz_)) != Z_OK) Fail();
  if (file_ != nullptr && std::fclose(file_) != 0) Fail();
  gz_ = nullptr;
  file_ = nullptr;
}

bool AtomicFileWriter::Write(std::string_view piece) {
  if (!ok_ || piece.empty()) return ok_;
  if (gz_ != nullptr) {
    ok_ = gzwrite(static_cast<gzFile>(gz_), piece.data(), static_cast<unsigned>(piece.size())) ==
          static_cast<int>(piece.size());
  } else {
    ok_ = std::fwrite(piece.data(), 1, piece.size(), file_) == piece.size();
  }
  if (!ok_) error_ = errno;
  return ok_;
}

void AtomicFileWriter::Fail() {
  if (ok_) error_ = errno;  // the first failure's reason
  ok_ = false;
}

Result<bool> AtomicFileWriter::Commit() {
  Close();
  committed_ = true;
  if (!ok_) {
    std::remove(temporary_.c_str());
    return InputError{path_, 0, std::string("cannot write: ") + std::strerror(error_ != 0 ? error_ : errno)};
  }
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
    std::remove(temporary_.c_str());
    return InputError{path_, 0, std::string("cannot rename into place: ") + std::strerror(errno)};
  }
  return true;
}

Result<bool> WriteFileAtomically(const std::string& path, const std::string& content) {
  AtomicFileWriter writer(path);
  writer.Write(content);
  return writer.Commit();
}

}  // namespace contextslam::frontend
