#include "core/util/file_io.h"

#include <cstdio>
#include <fstream>

#include "core/util/check.h"

namespace ag {

void WriteTextFile(const std::string& path, const std::string& text, const std::string& what,
                   const std::string& shown_path) {
  const std::string& name = shown_path.empty() ? path : shown_path;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  THROW_CHECK_MSG(out.good(), name << ": cannot write " << what);
  out << text;
  out.flush();
  THROW_CHECK_MSG(out.good(), name << ": write failed");
}

void ReplaceTextFile(const std::string& path, const std::string& text, const std::string& what) {
  const std::string tmp = path + ".tmp";
  WriteTextFile(tmp, text, what, path);
  THROW_CHECK_MSG(std::rename(tmp.c_str(), path.c_str()) == 0, path << ": cannot replace file");
}

}  // namespace ag
