#pragma once
// The output directory of a run: checked, made writable and locked before a run
// uses it, and guarded against a fresh run replacing an earlier one's results.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

namespace YAML {
class Node;
}

namespace coagulum {

// Whether p exists; a path that cannot be looked at (a symlink loop, a
// directory we may not enter) is an Error naming it.
bool present(const std::filesystem::path& p);

// Creates dir when missing and checks that it is a directory we may write to.
void prepare_directory(const std::filesystem::path& dir);

// DIR/.lock, locked (flock) for the whole run and holding the pid of the
// process that runs there: a second run into the same directory is refused
// before it reads or writes anything else there.
class DirLock {
 public:
  explicit DirLock(const std::filesystem::path& dir);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// A fresh run replaces what an earlier one left in its directory only when
// told to (--overwrite); an unfinished run is continued with --resume.
void refuse_to_replace(const std::filesystem::path& dir, bool overwrite);

// 128 random bits, made when a run is created and kept by its trajectory and
// every checkpoint, so that a resume can tell files of different runs apart.
std::string new_run_id();

// The scenario stored in a file of the run (text), parsed; where names the file.
YAML::Node load_yaml(const std::string& text, const std::string& where);

}  // namespace coagulum
