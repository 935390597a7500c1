#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <iterator>
#include <sstream>

#include "core/error.hpp"

namespace foldkit {

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  if (path == "-") return;
  // An existing non-regular destination (/dev/null, a FIFO, a terminal) is
  // written through: renaming a temporary over it would replace the device
  // with a plain file (as root, /dev/null itself), and there is nothing on it
  // that a half write could corrupt for a later reader.
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    file_ = std::make_unique<std::ofstream>(path, std::ios::binary);
    if (!*file_) throw Error("cannot open '" + path + "' for writing");
    direct_ = true;
    return;
  }
  // Same folder as the destination so rename() stays on one file system.
  tmp_ = path + ".tmp" + std::to_string(::getpid());
  // Preferably an unnamed file (O_TMPFILE): until commit() it has no name,
  // so a process killed with SIGKILL (which runs no destructor) leaves
  // nothing behind in the folder. File systems without O_TMPFILE, or no
  // /proc to reopen it through, fall back to the named temporary.
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
  anon_fd_ = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (anon_fd_ >= 0) {
    file_ = std::make_unique<std::ofstream>(proc_path(anon_fd_), std::ios::binary);
    if (*file_) return;
    ::close(anon_fd_);
    anon_fd_ = -1;
  }
  file_ = std::make_unique<std::ofstream>(tmp_, std::ios::binary | std::ios::trunc);
  if (!*file_) throw Error("cannot create '" + tmp_ + "' for writing '" + path + "'");
}

std::string AtomicFile::proc_path(int fd) {
  return "/proc/self/fd/" + std::to_string(fd);
}

AtomicFile::~AtomicFile() {
  if (file_ && !committed_ && !direct_) {
    file_->close();
    if (anon_fd_ < 0) std::remove(tmp_.c_str());
  }
  if (anon_fd_ >= 0) ::close(anon_fd_);
}

std::ostream& AtomicFile::stream() {
  return file_ ? static_cast<std::ostream&>(*file_) : std::cout;
}

void AtomicFile::commit() {
  if (!file_) {
    std::cout.flush();
    if (!std::cout) throw Error("writing to stdout failed");
    committed_ = true;
    return;
  }
  file_->flush();
  bool ok = static_cast<bool>(*file_);
  file_->close();
  if (direct_) {
    if (!ok) throw Error("writing '" + path_ + "' failed");
    committed_ = true;
    return;
  }
  // An unnamed file gets its temporary name only now, immediately before
  // the rename over the destination (linkat cannot replace an existing
  // file), so the window in which a kill leaves a named temporary is two
  // system calls long.
  if (ok && anon_fd_ >= 0) {
    std::remove(tmp_.c_str());
    ok = ::linkat(AT_FDCWD, proc_path(anon_fd_).c_str(), AT_FDCWD, tmp_.c_str(),
                  AT_SYMLINK_FOLLOW) == 0;
  }
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    std::remove(tmp_.c_str());
    throw Error("writing '" + path_ + "' failed (disk full or folder not writable?)");
  }
  committed_ = true;
}

void write_file_atomic(const std::string& path, const std::string& content) {
  AtomicFile f(path);
  f.stream().write(content.data(), static_cast<std::streamsize>(content.size()));
  f.commit();
}

std::string read_file(const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open '" + path + "' for reading");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error("reading '" + path + "' failed");
  return s;
}

}  // namespace foldkit
