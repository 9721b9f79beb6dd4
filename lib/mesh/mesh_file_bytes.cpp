// Reading a mesh file into memory, and gzip decompression with a size bound.

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "core/resource_limits.h"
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

// Bytes of `out` that zlib has written.
std::size_t filled(const std::vector<unsigned char>& out, const z_stream& zs) {
  return zs.next_out == nullptr ? 0 : static_cast<std::size_t>(zs.next_out - out.data());
}

// Gives zlib more output room, growing `out` geometrically up to the bound.
void make_room(std::vector<unsigned char>& out, z_stream& zs, const std::string& file) {
  if (zs.avail_out != 0) return;
  const std::size_t used = filled(out, zs);
  if (used == out.size()) {
    const auto limit = static_cast<std::size_t>(resource_limits().mesh_bytes);
    if (used >= limit)
      throw InputError(file, "",
                       "cannot read mesh: decompressed data of more than " +
                           limit_text("mesh_bytes", resource_limits().mesh_bytes));
    out.resize(std::min(limit, std::max<std::size_t>(used * 2, 1 << 20)));
  }
  zs.next_out = out.data() + used;
  // zlib counts in uInt; room above 1 GiB is handed over in several slices.
  zs.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - used, 1u << 30));
}

// True when the unread input starts another gzip member (magic 1f 8b); anything else is trailing
// garbage that gzip(1) also ignores.
bool another_member(const z_stream& zs) { return zs.avail_in >= 2 && zs.next_in[0] == 0x1f && zs.next_in[1] == 0x8b; }

}  // namespace

std::vector<unsigned char> gunzip_bytes(const std::vector<unsigned char>& gz, const std::string& file) {
  z_stream zs{};
  // 16 + MAX_WBITS: expect a gzip header and trailer, not a raw zlib stream.
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw RuntimeFailure("zlib: inflateInit2 failed");
  std::unique_ptr<z_stream, int (*)(z_stream*)> guard(&zs, &inflateEnd);
  std::vector<unsigned char> out;
  // The gzip trailer's ISIZE (RFC 1952: the input size mod 2^32) sizes the output up front, a
  // hint only: it is the last member's and may be forged, and make_room still checks the bound.
  if (gz.size() >= 18) {
    const std::size_t isize =
        gz[gz.size() - 4] | gz[gz.size() - 3] << 8 | gz[gz.size() - 2] << 16 | std::size_t{gz[gz.size() - 1]} << 24;
    out.resize(std::min<std::size_t>(isize, 64 * gz.size() + (1 << 20)));
  }
  std::size_t fed = 0;  // input handed to zlib so far, in uInt-sized slices
  while (true) {
    if (zs.avail_in == 0 && fed < gz.size()) {
      zs.next_in = const_cast<Bytef*>(gz.data() + fed);
      zs.avail_in = static_cast<uInt>(std::min<std::size_t>(gz.size() - fed, 1u << 30));
      fed += zs.avail_in;
    }
    if (zs.avail_in == 0)
      throw InputError(file, "byte " + std::to_string(gz.size()), "cannot read mesh: truncated gzip data");
    make_room(out, zs, file);
    const int rc = inflate(&zs, Z_NO_FLUSH);
    if (rc == Z_STREAM_END) {
      if (zs.avail_in == 0 && fed == gz.size()) break;
      if (zs.avail_in > 0 && !another_member(zs)) break;
      inflateReset(&zs);  // concatenated .gz files: the next member follows
    } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
      throw InputError(file, "byte " + std::to_string(fed - zs.avail_in),
                       std::string("cannot read mesh: corrupt gzip data (") +
                           (zs.msg ? zs.msg : "zlib error " + std::to_string(rc)) + ")");
    }
  }
  out.resize(filled(out, zs));
  return out;
}

}  // namespace pv::mesh_detail
