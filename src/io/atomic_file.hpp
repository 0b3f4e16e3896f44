// io/atomic_file: every file tumble writes goes through here. Content is
// written to "<path>.tmp-<pid>", flushed to disk, then renamed over <path>,
// so a crash or Ctrl-C leaves either the old file or the new one, never a
// torn one.
#pragma once
#include <functional>
#include <string>

namespace tumble::io {

// Writes `content` to `path` atomically. Throws std::runtime_error naming the
// path on failure; the temporary is removed.
void write_file_atomically(const std::string& path, const std::string& content);

// For writers that need a file name (HDF5, libpng): `writer` writes to the
// temporary name it is given; on success the temporary is renamed to `path`.
void write_via_temporary(const std::string& path,
                         const std::function<void(const std::string& tmp_path)>& writer);

}  // namespace tumble::io
