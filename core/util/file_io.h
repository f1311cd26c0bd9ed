// Writing text files so that a failure is an error naming the file and never destroys what was
// saved before. Thread-safe (no shared state).
#pragma once

#include <fstream>
#include <string>
#include <vector>

namespace ag {

// Writes `text` to `path` (binary, truncating). Throws CheckError naming `what` and `shown_path`
// (default: `path`; a temporary file's errors name the file it stands for).
void WriteTextFile(const std::string& path, const std::string& text, const std::string& what,
                   const std::string& shown_path = "");

// WriteTextFile to `path`.tmp, then renames it over `path`.
void ReplaceTextFile(const std::string& path, const std::string& text, const std::string& what);

}  // namespace ag

namespace ag {

// A file written in one piece: everything goes to `path`.tmp, and Commit() renames it over `path`
// once it is complete, so a failed or killed run never leaves half a file where a good one was.
// Without Commit() (an exception, an early return) the temporary file is removed. Not thread-safe.
class AtomicOutputFile {
 public:
  // Throws CheckError naming `path` and `what` if the folder cannot be written.
  AtomicOutputFile(const std::string& path, const std::string& what);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;
  std::ostream& Stream() { return out_; }
  void Commit();  // throws CheckError on a failed write or rename

 private:
  std::string path_, tmp_, what_;
  std::ofstream out_;
  bool committed_ = false;
};

// For a command about to write `path`: throws std::invalid_argument naming `option` unless the
// file can be created or replaced there (its folder exists and is writable, it is not a folder)
// and it is none of `inputs` (the same file by any name). Checked before the work starts, so a
// long run is never lost to an unwritable output at its end.
void CheckOutputPath(const std::string& path, const std::string& option,
                     const std::vector<std::string>& inputs = {});

}  // namespace ag
