#pragma once
// What every program does with the user's input when it refuses it, worded once (issue 13):
// the raw text echoed only as printable characters and cut short, numbers at a precision a
// person reads, and one verdict with one wording for "this path must be a readable regular
// file" and "this path must be a file we can create".

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace duo::input {

//! `raw` as a message may show it: control characters and bytes that are not UTF-8 written as
//! \n, \t or \xNN, and at most `max_chars` characters of it followed by "..." when longer.
std::string printable(std::string_view raw, std::size_t max_chars = 80);

//! A path as a message may show it: printable() with room for any path the system accepts
//! (PATH_MAX), since a path cut at 80 characters no longer says which file is meant.
std::string printable_path(const std::filesystem::path& path);

//! A number for a message: a whole number below 1e15 in full (1450, 100000000), anything else
//! to six significant digits (1e+308, 0.3, 1e-09), "nan", "inf".
std::string number(double v);

//! "" when `path` is a regular file this process can read, else why not, in the one wording:
//! "no such file", "is a directory, not a file", "is not a regular file", "cannot be read".
std::string file_problem(const std::filesystem::path& path);

//! "" when a file can be created (or replaced) at `path`, else why not: "is a directory, not
//! a file", "its directory <dir> does not exist", "the name is empty".
std::string output_problem(const std::filesystem::path& path);

//! "<printable path>: <problem>", the one line both checks give (empty problem: empty line).
std::string path_message(const std::filesystem::path& path, const std::string& problem);

}  // namespace duo::input
