#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <streambuf>

#include "common/error.hpp"

namespace auvmag {
namespace {

namespace fs = std::filesystem;

fs::path folderOf(const fs::path& target) {
  return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

std::string temporaryPrefix(const fs::path& target) {
  return "." + target.filename().string() + ".tmp-";
}

fs::path namedTemporary(const fs::path& target) {
  std::random_device rd;
  return folderOf(target) / (temporaryPrefix(target) + std::to_string(getpid()) + "-" +
                             std::to_string(rd() % 1000000));
}

// The pid in "<pid>" or "<pid><non-digit>…", or 0 when the text does not start so.
pid_t leadingPid(const std::string& text) {
  long long pid = 0;
  std::size_t i = 0;
  for (; i < text.size() && text[i] >= '0' && text[i] <= '9'; ++i) {
    pid = pid * 10 + (text[i] - '0');
    if (pid > std::numeric_limits<pid_t>::max()) return 0;
  }
  return i == 0 ? 0 : static_cast<pid_t>(pid);
}

struct DescriptorCloser {
  int fd;
  ~DescriptorCloser() { close(fd); }
};

bool processRuns(pid_t pid) { return kill(pid, 0) == 0 || errno != ESRCH; }

// The data on the disk before the file gets its name, so that after a power cut the name
// never points at a file the journal has but whose blocks were still in the page cache.
void syncData(int fd, const std::string& path) {
  while (fdatasync(fd) != 0) {
    if (errno == EINTR) continue;
    // Pipes, /dev/null and some network file systems cannot sync: nothing more to do there.
    if (errno == EINVAL || errno == EROFS) return;
    throw Error("cannot write " + path + ": " + std::strerror(errno));
  }
}

// The new name itself made durable; best effort, as not every file system syncs folders.
void syncFolder(const fs::path& target) {
  const int fd = open(folderOf(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  fsync(fd);
  close(fd);
}

void writeNamed(const fs::path& target, const std::string& path,
                const std::function<void(std::ostream&)>& write) {
  const fs::path tmp = namedTemporary(target);
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw Error("cannot write " + path + ": " + std::strerror(errno));
      write(out);
      out.flush();
      if (!out) throw Error("cannot write " + path + ": write failed (disk full?)");
    }
    const int fd = open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Error("cannot write " + path + ": " + std::strerror(errno));
    const DescriptorCloser closer{fd};
    syncData(fd, path);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw Error("cannot write " + path + ": " + ec.message());
    syncFolder(target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
}

#ifdef O_TMPFILE
// An ostream onto a file descriptor (the unnamed file has no path an ofstream could open).
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    for (const char* p = pbase(); p < pptr();) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      p += n;
    }
    setp(buffer_, buffer_ + sizeof buffer_);
    return true;
  }

  int fd_;
  char buffer_[1 << 16];
};

// Gives the finished unnamed file its name: straight to the target when there is none yet,
// else a temporary name renamed over it (a link cannot replace a file).
void linkOver(int fd, const fs::path& target, const std::string& path) {
  const std::string proc = "/proc/self/fd/" + std::to_string(fd);
  if (linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, target.c_str(), AT_SYMLINK_FOLLOW) == 0) return;
  if (errno != EEXIST) throw Error("cannot write " + path + ": " + std::strerror(errno));
  const fs::path tmp = namedTemporary(target);
  if (linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) {
    throw Error("cannot write " + path + ": " + std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot write " + path + ": " + ec.message());
  }
}

// False when this folder or system cannot make unnamed files (the caller names one instead).
bool writeUnnamed(const fs::path& target, const std::string& path,
                  const std::function<void(std::ostream&)>& write) {
  if (access("/proc/self/fd", X_OK) != 0) return false;
  const int fd = open(folderOf(target).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd < 0) return false;
  // Closing the descriptor is all the clean-up an unnamed file needs, on any exit.
  const DescriptorCloser closer{fd};
  DescriptorBuffer buffer(fd);
  std::ostream out(&buffer);
  write(out);
  out.flush();
  if (!out) throw Error("cannot write " + path + ": write failed (disk full?)");
  syncData(fd, path);
  linkOver(fd, target, path);
  syncFolder(target);
  return true;
}
#endif

}  // namespace

void removeStaleTemporaries(const std::string& path) {
  const fs::path target(path);
  const std::string prefix = temporaryPrefix(target);
  std::error_code ec;
  for (fs::directory_iterator it(folderOf(target), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const pid_t pid = leadingPid(name.substr(prefix.size()));
    if (pid <= 0 || processRuns(pid)) continue;
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
}

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  const fs::path target(path);
  removeStaleTemporaries(path);
#ifdef O_TMPFILE
  if (writeUnnamed(target, path, write)) return;
#endif
  writeNamed(target, path, write);
}

}  // namespace auvmag
