#pragma once

// Command lines for people to read and paste into a POSIX shell. Nothing here runs a shell:
// children are started with an argument vector (child_process.h).

#include <string>
#include <vector>

namespace fdit::process {

// `word` as one shell word: as it is when it holds only characters no shell treats specially
// (letters, digits, _ . / = , : + - @ %), otherwise in single quotes, a ' inside written '\''.
// The empty word is ''.
std::string shellQuote(const std::string& word);

// `words` as one shell line: each quoted by shellQuote, separated by single spaces.
std::string shellLine(const std::vector<std::string>& words);

}  // namespace fdit::process
