// The -o/--output file of every `bamboo` command (see output_file.h).
#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <vector>

#include "bamboo/error.h"

namespace bamboo::cli {
namespace {

[[noreturn]] void fail(const std::string& path, int error) {
  throw InputError(path + ": cannot write: " + std::strerror(error));
}

// the whole of `text`, retried over short writes and signals; false with errno set
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// a device or FIFO cannot be replaced by a rename: write to it and check every step
void write_in_place(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) fail(path, errno);
  if (!write_all(fd, text)) {
    const int error = errno;
    ::close(fd);
    fail(path, error);
  }
  if (::close(fd) != 0) fail(path, errno);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::string output_path(const Args& args) {
  if (args.has("o") && args.has("output"))
    throw InputError("-o and --output: give the output file once");
  return args.has("o") ? args.text("o") : args.text("output", "");
}

void write_file_atomically(const std::string& path, const std::string& text) {
  struct stat existing {};
  const bool exists = ::stat(path.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) fail(path, EISDIR);
  if (exists && !S_ISREG(existing.st_mode)) return write_in_place(path, text);

  // the temporary file sits beside the target, so the rename stays on one file system
  const std::string folder = folder_of(path);
  const auto slash = path.rfind('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  std::string pattern = folder + "/." + name + ".tmp-XXXXXX";
  std::vector<char> temp(pattern.begin(), pattern.end());
  temp.push_back('\0');
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) fail(path, errno);
  const std::string temp_path(temp.data());

  // the file gets the mode a plain create would give it (or keeps the one it had)
  mode_t mode = existing.st_mode & 07777;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  int error = 0;
  if (::fchmod(fd, mode) != 0 || !write_all(fd, text) || ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(temp_path.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(temp_path.c_str());
    fail(path, error);
  }
  // make the rename itself durable; a folder that cannot be synced is no reason to fail
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void emit(const Args& args, const std::string& text) {
  const std::string path = output_path(args);
  if (!path.empty()) return write_file_atomically(path, text + '\n');
  std::cout << text << '\n' << std::flush;
  if (!std::cout) throw InputError("stdout: cannot write");
}

}  // namespace bamboo::cli
