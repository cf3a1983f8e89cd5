// SPDX-License-Identifier: GPL-3.0-or-later
// A file the generator writes (an export, an image, a CSV) that appears whole
// or not at all: it is written under a temporary name in the same directory
// and renamed into place only once every write and the close succeeded. A
// full disk, a file-size limit or a crash never leaves a partial file under
// the name the user gave.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "util/printable.h"

namespace fpo::gen {

class OutputFile {
 public:
  enum class Use {
    Stream,  // written through stream()
    ByName,  // written by another writer (an EXR library) to temp_path()
  };

  // Opens the temporary file; throws std::runtime_error "cannot write 'PATH': why".
  explicit OutputFile(std::string path, Use use = Use::Stream) : path_(std::move(path)) {
    struct stat info {};
    // A device or a pipe (/dev/stdout, a FIFO) cannot be replaced by a rename:
    // it is written in place.
    direct_ = ::stat(path_.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode);
    if (path_.empty()) fail("an empty file name");
    if (direct_) {
      temp_ = path_;
      if (use == Use::Stream && !(stream_ = std::fopen(path_.c_str(), "wb"))) fail(std::strerror(errno));
      return;
    }
    const bool replacing = ::stat(path_.c_str(), &info) == 0 && S_ISREG(info.st_mode);
    // A file the user may not write is not replaced behind their back.
    if (replacing && ::access(path_.c_str(), W_OK) != 0) fail(std::strerror(errno));
    temp_ = temporary_name(path_);
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) fail(std::strerror(errno));
    if (replacing) ::fchmod(fd, info.st_mode & 07777);  // the new contents keep the old file's mode
    if (use == Use::ByName) {
      ::close(fd);
      return;
    }
    stream_ = ::fdopen(fd, "wb");
    if (!stream_) {
      const int error = errno;
      ::close(fd);
      ::unlink(temp_.c_str());
      fail(std::strerror(error));
    }
  }
  ~OutputFile() { discard(); }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  FILE* stream() const { return stream_; }
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

  void write(std::string_view bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stream_) != bytes.size()) fail(std::strerror(errno));
  }

  // Checks every write and the close, then renames into place; on a failure
  // the temporary file is removed and std::runtime_error thrown.
  void commit() {
    if (stream_) {
      // errno still holds the reason of a failed fprintf (EFBIG, ENOSPC, ...).
      const bool written = !std::ferror(stream_) && std::fflush(stream_) == 0;
      const int write_error = errno;
      errno = 0;
      const bool closed = std::fclose(stream_) == 0;
      const int close_error = errno;
      stream_ = nullptr;
      if (!written) fail(std::strerror(write_error != 0 ? write_error : EIO));
      if (!closed) fail(std::strerror(close_error != 0 ? close_error : EIO));
    }
    if (!direct_ && std::rename(temp_.c_str(), path_.c_str()) != 0) fail(std::strerror(errno));
    committed_ = true;
  }

  // Removes the temporary file (nothing under the final name): a writer that
  // gives up calls it, the destructor does it when commit() did not run.
  void discard() {
    if (stream_) std::fclose(stream_);
    stream_ = nullptr;
    if (!committed_ && !direct_ && !temp_.empty()) ::unlink(temp_.c_str());
    committed_ = true;
  }

  // `message` with the temporary name a writer reported replaced by the
  // final one, so the user reads the name they gave.
  std::string named(std::string message) const {
    for (std::size_t at; !direct_ && (at = message.find(temp_)) != std::string::npos;)
      message.replace(at, temp_.size(), path_);
    return message;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    discard();
    throw std::runtime_error("cannot write '" + printable(path_) + "': " + why);
  }

  // ".NAME.tmp-PID-COUNT" in the directory of `path`: the same file system,
  // so the rename is atomic, and hidden from a plain ls.
  static std::string temporary_name(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::size_t slash = path.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    return dir + "." + base + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  }

  std::string path_;
  std::string temp_;
  FILE* stream_ = nullptr;
  bool direct_ = false;
  bool committed_ = false;
};

}  // namespace fpo::gen
