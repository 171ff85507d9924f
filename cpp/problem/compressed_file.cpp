#include "objsearch/compressed_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <climits>

#include "objsearch/error.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch {

bool is_gzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

bool has_gz_suffix(const std::string& path) {
  return path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
}

std::string gunzip(const std::string& bytes, const std::string& source) {
  z_stream zs{};
  // 16 + MAX_WBITS: a gzip header and trailer (CRC and length checked).
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw Error(source + ": cannot start zlib");
  std::string out;
  std::size_t in_done = 0;
  char buffer[1 << 16];
  int rc = Z_OK;
  while (true) {
    if (zs.avail_in == 0 && in_done < bytes.size()) {
      const std::size_t n = std::min<std::size_t>(bytes.size() - in_done, UINT_MAX);
      zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + in_done));
      zs.avail_in = static_cast<uInt>(n);
      in_done += n;
    }
    zs.next_out = reinterpret_cast<Bytef*>(buffer);
    zs.avail_out = sizeof buffer;
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buffer, sizeof buffer - zs.avail_out);
    if (out.size() > kMaxInflatedBytes) {
      inflateEnd(&zs);
      throw Error(source + ": inflates past " + std::to_string(kMaxInflatedBytes >> 30) +
                  " GiB (the limit for a compressed file)");
    }
    if ((out.size() & 0xFFFFF) < sizeof buffer) StopScope::poll(source.c_str());
    if (rc == Z_STREAM_END) {
      // Another member may follow (cat a.gz b.gz), as gunzip reads it.
      if (zs.avail_in == 0 && in_done == bytes.size()) break;
      if (inflateReset(&zs) != Z_OK) break;
      continue;
    }
    if (rc == Z_BUF_ERROR && zs.avail_in == 0 && in_done == bytes.size()) break;  // truncated
    if (rc != Z_OK) break;
  }
  const std::string why = zs.msg ? zs.msg : "";
  inflateEnd(&zs);
  if (rc != Z_STREAM_END)
    throw Error(source + ": not a whole gzip stream (" + (why.empty() ? std::string("it ends early") : why) + ")");
  return out;
}

std::string gzip(const std::string& text) {
  z_stream zs{};
  if (deflateInit2(&zs, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error("cannot start zlib");
  std::string out;
  out.resize(deflateBound(&zs, text.size()));
  std::size_t in_done = 0;
  int rc = Z_OK;
  do {
    if (zs.avail_in == 0 && in_done < text.size()) {
      const std::size_t n = std::min<std::size_t>(text.size() - in_done, UINT_MAX);
      zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data() + in_done));
      zs.avail_in = static_cast<uInt>(n);
      in_done += n;
    }
    if (zs.total_out == out.size()) out.resize(out.size() * 2 + 64);
    zs.next_out = reinterpret_cast<Bytef*>(&out[zs.total_out]);
    zs.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - zs.total_out, UINT_MAX));
    rc = deflate(&zs, in_done == text.size() ? Z_FINISH : Z_NO_FLUSH);
  } while (rc == Z_OK || rc == Z_BUF_ERROR);
  const std::size_t written = zs.total_out;
  deflateEnd(&zs);
  if (rc != Z_STREAM_END) throw Error("zlib could not compress");
  out.resize(written);
  return out;
}

}  // namespace objsearch
