// Atomic output: data is written to a temporary file in the destination's
// folder and renamed over the destination only by commit(), so an interrupted
// tool never leaves a half-written file that Make would take as up to date.
// The temporary has no name while it is written (O_TMPFILE where the file
// system supports it), so even SIGKILL leaves no partial file behind.
// The path "-" writes to stdout directly (nothing to rename), and so does an
// existing non-regular file such as /dev/null or a FIFO (written through,
// never replaced).
#pragma once
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

namespace foldkit {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  void commit();  // flush, fsync-free rename; throws Error naming the path
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::unique_ptr<std::ofstream> file_;
  bool committed_ = false;
  bool direct_ = false;  // non-regular destination: no temporary, no rename
  int anon_fd_ = -1;     // the unnamed temporary (O_TMPFILE), or -1
  static std::string proc_path(int fd);
};

// Convenience: writes `content` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& content);

// Reads a whole file ("-" = stdin) into a string; throws Error naming the path.
std::string read_file(const std::string& path);

}  // namespace foldkit
