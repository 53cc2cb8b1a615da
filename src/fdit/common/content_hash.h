#pragma once

#include <string>
#include <string_view>

namespace fdit {

// 64-bit FNV-1a of the bytes, as 16 lower-case hex digits. It identifies a scene file's
// content in a trace header; it is not a cryptographic hash.
std::string contentHash(std::string_view bytes);

// The same hash of a file's bytes, read in pieces (a program of any size in constant memory).
// InputError naming `what` when it cannot be read.
std::string fileContentHash(const std::string& path, const std::string& what);

}  // namespace fdit
