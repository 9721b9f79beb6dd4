// Reading a mesh file into memory, and gzip decompression with a size bound.

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <memory>
#include <optional>

#include "core/error.h"
#include "core/resource_limits.h"
#include "mesh/deflate_size.h"
#include "mesh/mesh_loaders.h"

namespace pv::mesh_detail {

std::vector<unsigned char> read_file_bytes(const std::filesystem::path& path, const std::string& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(file, "", "cannot read mesh: " + ec.message());
  const auto limit = static_cast<std::uintmax_t>(resource_limits().mesh_bytes);
  if (size > limit)
    throw InputError(file, "",
                     "cannot read mesh: " + std::to_string(size) + " bytes, more than " +
                         limit_text("mesh_bytes", resource_limits().mesh_bytes));
  // fopen rather than ifstream: errno gives the reason (permission denied, ...).
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(file, "", std::string("cannot read mesh: ") + std::strerror(errno));
  std::vector<unsigned char> bytes(size);
  if (size > 0 && std::fread(bytes.data(), 1, size, f.get()) != size)
    throw InputError(file, "", "cannot read mesh: read error");
  return bytes;
}

namespace {

// True when the unread input starts another gzip member (magic 1f 8b); anything else is trailing
// garbage that gzip(1) also ignores.
bool another_member(const z_stream& zs) { return zs.avail_in >= 2 && zs.next_in[0] == 0x1f && zs.next_in[1] == 0x8b; }

// Inflates every member of `gz` through a 1 MiB window, handing each piece to `sink(data, size)`.
// Nothing but the window is held here: what to keep is the sink's choice.
template <class Sink>
void inflate_gzip(const std::vector<unsigned char>& gz, const std::string& file, Sink sink) {
  z_stream zs{};
  // 16 + MAX_WBITS: expect a gzip header and trailer, not a raw zlib stream.
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw RuntimeFailure("zlib: inflateInit2 failed");
  std::unique_ptr<z_stream, int (*)(z_stream*)> guard(&zs, &inflateEnd);
  std::vector<unsigned char> window(1 << 20);
  std::size_t fed = 0;  // input handed to zlib so far, in uInt-sized slices
  while (true) {
    if (zs.avail_in == 0 && fed < gz.size()) {
      zs.next_in = const_cast<Bytef*>(gz.data() + fed);
      zs.avail_in = static_cast<uInt>(std::min<std::size_t>(gz.size() - fed, 1u << 30));
      fed += zs.avail_in;
    }
    if (zs.avail_in == 0)
      throw InputError(file, "byte " + std::to_string(gz.size()), "cannot read mesh: truncated gzip data; expected a complete gzip stream");
    zs.next_out = window.data();
    zs.avail_out = static_cast<uInt>(window.size());
    const int rc = inflate(&zs, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_BUF_ERROR && rc != Z_STREAM_END)
      throw InputError(file, "byte " + std::to_string(fed - zs.avail_in),
                       std::string("cannot read mesh: corrupt gzip data (") +
                           (zs.msg ? zs.msg : "zlib error " + std::to_string(rc)) + ")");
    sink(window.data(), window.size() - zs.avail_out);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0 && fed == gz.size()) break;
      if (zs.avail_in > 0 && !another_member(zs)) break;
      inflateReset(&zs);  // concatenated .gz files: the next member follows
    }
  }
}

}  // namespace

// Two passes: the first counts what the stream yields against mesh_bytes and keeps nothing, so a
// gzip bomb (10 MiB inflating to 10 GiB) costs two small tables and well under a second
// (deflate_size.h; when that fast count gives up, zlib counts, and says what is wrong); the second
// fills a buffer of the counted size. Neither the gzip trailer's size (the last member's, mod
// 2^32, and forgeable) nor geometric growth decides what is allocated.
std::vector<unsigned char> gunzip_bytes(const std::vector<unsigned char>& gz, const std::string& file) {
  const auto limit = static_cast<std::size_t>(resource_limits().mesh_bytes);
  auto over_limit = [&] {
    return InputError(
        file, "",
        "cannot read mesh: decompressed data of more than " + limit_text("mesh_bytes", resource_limits().mesh_bytes));
  };
  std::optional<std::size_t> size = gzip_inflated_size(gz, limit);
  if (!size) {
    size = 0;
    inflate_gzip(gz, file, [&](const unsigned char*, std::size_t n) {
      if ((*size += n) > limit) throw over_limit();
    });
  }
  if (*size > limit) throw over_limit();
  std::vector<unsigned char> out(*size);
  std::size_t filled = 0;
  inflate_gzip(gz, file, [&](const unsigned char* data, std::size_t n) {
    if (n == 0) return;  // an empty member: out.data() may be null, which memcpy must not get
    if (n > out.size() - filled) {  // only if the two counts disagree: still within the limit
      if (filled + n > limit) throw over_limit();
      out.resize(filled + n);
    }
    std::memcpy(out.data() + filled, data, n);
    filled += n;
  });
  out.resize(filled);
  return out;
}

}  // namespace pv::mesh_detail
