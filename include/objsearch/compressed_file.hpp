#pragma once
// gzip in and out (zlib), so that a file named *.gz is read and written
// like any other: problems and plans compress about 100-fold.
#include <cstddef>
#include <string>

namespace objsearch {

/// Inflated text may not grow past this (a "gzip bomb" of a few kB would
/// otherwise take all memory before anything could be checked).
inline constexpr std::size_t kMaxInflatedBytes = std::size_t(4) << 30;

/// True when `bytes` start with gzip's magic number (1f 8b).
bool is_gzip(const std::string& bytes);
/// Inflates a gzip stream (several members are concatenated, as gunzip does);
/// throws Error naming `source` on a damaged or truncated stream, or past
/// kMaxInflatedBytes.
std::string gunzip(const std::string& bytes, const std::string& source);
/// A gzip stream of `text` (zlib's default level).
std::string gzip(const std::string& text);
/// True when `path` ends in ".gz": written compressed.
bool has_gz_suffix(const std::string& path);

}  // namespace objsearch
