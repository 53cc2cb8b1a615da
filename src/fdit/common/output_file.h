#pragma once

// Writing a user's output so that no failure loses a file (README, "Limits and safety"):
// the bytes go to a temporary of a name no other run uses, beside the target (so the final
// rename stays in one file system), and only a complete file is renamed over the target. A
// failure removes nothing but that temporary; the file that was there before stays as it was.

#include <fstream>
#include <string>
#include <vector>

namespace fdit {

// Throws UsageError when `path` cannot take an output: something other than a regular file is
// there (through links: a folder, a FIFO, a device, a socket), or its file name is too long
// once the temporary's ".xxxxxx.partial" is added. `label` begins the message: "--path
// /dev/null: it is a character device, not a regular file; an output is a regular file or a
// name not yet taken".
void checkOutputTarget(const std::string& label, const std::string& path);

// Creates a new, empty file "<target>.<random>.partial" beside `target` (exclusively: two runs
// never share one) and returns its name. Throws UsageError when it cannot be created (no such
// folder, no permission) or when `target` is not a regular file (checkOutputTarget).
std::string claimTemporaryBeside(const std::string& target);

// Creates the folder `dir` and its parents where missing (an output folder: --out, --csv,
// --plots). Throws UsageError naming it and why when that fails (a file in the way, no
// permission), so a user's mistake is never an internal error.
void createOutputFolder(const std::string& dir);

// Renames `temporary` over `target`; throws UsageError naming both when that fails.
void renameOver(const std::string& temporary, const std::string& target);

// An output file that appears under its name only when complete: the bytes go to a temporary
// beside it (claimTemporaryBeside), commit() renames that onto the target, and an OutputFile
// destroyed without commit() (an error, an exception) removes the temporary.
class OutputFile {
 public:
  explicit OutputFile(std::string path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  const std::string& temporaryPath() const { return partial_; }
  // Flushes, closes and renames; throws UsageError when any of it fails (a full disk, ...).
  void commit();

 private:
  std::string path_;
  std::string partial_;
  std::ofstream out_;
  bool committed_ = false;
};

// A file a command reads or writes and what it is to the user: for outputs the option that
// names it ("--out"), for inputs a phrase ("the --scene file", "the URDF the scene reads").
struct NamedFile {
  std::string role;
  std::string path;
};

// The one output policy every command follows, called before any work with every file the
// command reads and writes. Throws UsageError when an output is not a regular file where it
// exists (checkOutputTarget), when it is one of the inputs — the same file by device and
// inode, so through symbolic and hard links too — or when two outputs name the same file, e.g.
// "--path corridor.yaml would replace the --scene file; an output never replaces an input, so
// choose another name". Empty paths are skipped.
void refuseOutputsOverInputs(const std::vector<NamedFile>& outputs,
                             const std::vector<NamedFile>& inputs);

}  // namespace fdit
