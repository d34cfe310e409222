#pragma once
// Files that are never seen half-written, and the advisory locks that tell a live run from a
// dead one (results folders, sweep folders).
#include <filesystem>
#include <string>

namespace clod {

/// Writes through a temporary file of this process and renames it: never a half-written file.
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

/// An exclusive flock on `path`, not waiting; -1 when another process holds it.
int try_lock(const std::filesystem::path& path);
/// Another process holds the lock on `path`.
bool lock_busy(const std::filesystem::path& path);

}  // namespace clod
