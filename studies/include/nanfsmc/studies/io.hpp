// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Files of a study, written so that an interrupted or failed run never leaves an incomplete file
// under its final name: each is written to "<name>.tmp-<pid>" first, flushed, closed and renamed.
#include <functional>
#include <string>

namespace nanfsmc::studies {

/// Creates the directory and its parents (like mkdir -p); throws std::runtime_error naming it.
void make_directories(const std::string& dir);
/// Writes `text` to `path` atomically (see above); throws std::runtime_error naming the file.
void write_text_file(const std::string& path, const std::string& text);
/// Lets `write(tmp_path)` write the file under a temporary name (returning false on failure), then
/// renames it to `path`; throws std::runtime_error naming the file.
void write_file_atomically(const std::string& path, const std::function<bool(const std::string&)>& write);

/// printf into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace nanfsmc::studies
