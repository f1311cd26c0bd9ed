#include "core/util/file_io.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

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

namespace ag {

AtomicOutputFile::AtomicOutputFile(const std::string& path, const std::string& what)
    : path_(path), tmp_(path + ".tmp"), what_(what) {
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  THROW_CHECK_MSG(out_.good(), path_ << ": cannot write " << what_);
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed_) return;
  out_.close();
  std::remove(tmp_.c_str());
}

void AtomicOutputFile::Commit() {
  out_.flush();
  THROW_CHECK_MSG(out_.good(), path_ << ": write failed (" << what_ << ")");
  out_.close();
  THROW_CHECK_MSG(std::rename(tmp_.c_str(), path_.c_str()) == 0,
                  path_ << ": cannot replace file (" << what_ << ")");
  committed_ = true;
}

void CheckOutputPath(const std::string& path, const std::string& option,
                     const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) {
    throw std::invalid_argument(option + " " + path + ": " + why);
  };
  if (path.empty()) fail("empty path");
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) fail("is a folder, not a file");
  const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) fail("the folder " + parent.string() + " does not exist");
  for (const auto& input : inputs) {
    if (input.empty()) continue;
    const bool same = fs::exists(p, ec) && fs::exists(input, ec) ? fs::equivalent(p, input, ec)
                                                                 : fs::weakly_canonical(p, ec) ==
                                                                       fs::weakly_canonical(input, ec);
    if (same) fail("is an input of this command; it would be overwritten");
  }
  // Writable: create and remove a probe file beside it (the output itself is left alone).
  const std::string probe = (parent / (".ag_write_probe_" + p.filename().string())).string();
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    if (!out.good()) fail("cannot write in " + parent.string());
  }
  std::remove(probe.c_str());
}

}  // namespace ag
