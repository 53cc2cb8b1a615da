#pragma once

// Paths a user's file names (a campaign's scenes, a recipe's scenes), as the commands that use
// them will name them.

#include <filesystem>
#include <string>

namespace fdit {

// `file` relative to `base` (the naming file's folder), with links and ".." resolved: relative
// to the working directory when it lies below it, else absolute. Never throws: a path the
// file system refuses to resolve (a name longer than it allows, a loop of links) comes back
// joined as it was written, for the caller's "no such file" check to report.
std::string commandPath(const std::filesystem::path& base, const std::string& file);

// Whether `path` names a regular file (through links); false, never an exception, for a path
// the file system refuses.
bool isRegularFile(const std::string& path);

}  // namespace fdit
