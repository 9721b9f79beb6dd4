// Walking the headers of PNG and EXR files before their decoders do, to bound each claim by the
// bytes the file really has. The EXR layout is OpenEXR's "OpenEXR File Layout" document: magic,
// version and flags, then per part a header of (name, type, size, value) attributes ending in a
// NUL, then per part a table of chunk offsets (8 bytes each), then the chunks.
#include "image/image_claims.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/resource_limits.h"

namespace pv {
namespace {

// Reads a file front to back, knowing how many bytes are left; every failure names the byte.
class Cursor {
 public:
  Cursor(const std::filesystem::path& path, std::uint64_t size) : in_(path, std::ios::binary), size_(size) {}
  bool open() const { return static_cast<bool>(in_); }
  std::uint64_t left() const { return size_ - pos_; }
  std::uint64_t pos() const { return pos_; }
  // Most reasons are a claim larger than what holds it; those say what was expected themselves.
  [[noreturn]] void fail(const std::string& why) const {
    const bool says_expected = why.find("; expected") != std::string::npos;
    throw InputError(file_, "header",
                     "byte " + std::to_string(pos_) + ": " + why +
                         (says_expected ? "" : "; expected a well-formed header whose sizes fit the file"));
  }
  void set_file(const std::string& file) { file_ = file; }
  void read(void* out, std::uint64_t n) {
    if (n > left()) fail("the file ends " + std::to_string(n - left()) + " bytes too soon; expected a complete header");
    in_.read(static_cast<char*>(out), static_cast<std::streamsize>(n));
    if (!in_) fail("read error");
    pos_ += n;
  }
  void skip(std::uint64_t n) {
    if (n > left()) fail("the file ends " + std::to_string(n - left()) + " bytes too soon; expected a complete header");
    in_.seekg(static_cast<std::streamoff>(n), std::ios::cur);
    pos_ += n;
  }
  std::uint32_t le32() {
    unsigned char b[4];
    read(b, 4);
    return b[0] | b[1] << 8 | b[2] << 16 | static_cast<std::uint32_t>(b[3]) << 24;
  }
  bool next_is_not_nul() {
    if (left() == 0) fail("the file ends inside the header list; expected a NUL after the last header");
    return in_.peek() != 0;
  }
  std::uint8_t byte() {
    std::uint8_t b;
    read(&b, 1);
    return b;
  }
  // A NUL-terminated name of at most `max` bytes ("" for the NUL alone).
  std::string name(std::size_t max, const char* what) {
    std::string s;
    for (char c; (c = static_cast<char>(byte())) != '\0';) {
      s.push_back(c);
      if (s.size() > max) fail(std::string(what) + " longer than " + std::to_string(max) + " bytes");
    }
    return s;
  }

 private:
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
  std::string file_;
};

// ---- EXR ----

constexpr std::uint32_t kExrMagic = 20000630;
constexpr std::uint32_t kTiledFlag = 0x200, kLongNamesFlag = 0x400, kNonImageFlag = 0x800, kMultipartFlag = 0x1000;

// What the chunk count of one part depends on.
struct ExrPart {
  bool has_window = false;
  std::int64_t width = 0, height = 0;
  int compression = -1;
  bool has_tiles = false;
  std::uint32_t tile_x = 0, tile_y = 0;
  int level_mode = 0, rounding = 0;  // 0 one level, 1 mipmap, 2 ripmap; 0 down, 1 up
  std::string type;                  // multi-part: "scanlineimage", "tiledimage", "deepscanline", "deeptile"
  std::int64_t chunk_count = -1;     // multi-part: the chunkCount attribute
};

// The value sizes of OpenEXR's fixed-size attribute types.
const std::map<std::string, std::uint32_t>& fixed_sizes() {
  static const std::map<std::string, std::uint32_t> sizes = {{"box2i", 16},
                                                             {"box2f", 16},
                                                             {"compression", 1},
                                                             {"lineOrder", 1},
                                                             {"envmap", 1},
                                                             {"float", 4},
                                                             {"double", 8},
                                                             {"int", 4},
                                                             {"v2i", 8},
                                                             {"v2f", 8},
                                                             {"v2d", 16},
                                                             {"v3i", 12},
                                                             {"v3f", 12},
                                                             {"v3d", 24},
                                                             {"m33f", 36},
                                                             {"m33d", 72},
                                                             {"m44f", 64},
                                                             {"m44d", 128},
                                                             {"chromaticities", 32},
                                                             {"keycode", 28},
                                                             {"timecode", 8},
                                                             {"rational", 8},
                                                             {"tiledesc", 9},
                                                             {"deepImageState", 1}};
  return sizes;
}

std::int32_t as_signed(std::uint32_t v) {
  std::int32_t s;
  std::memcpy(&s, &v, 4);
  return s;
}

// A channel list: NUL-terminated names, each followed by type, pLinear, reserved, x and y
// sampling (16 bytes), the list ended by a NUL; all inside the attribute's `size` bytes.
void check_channel_list(Cursor& c, std::uint32_t size) {
  const std::uint64_t end = c.pos() + size;
  while (true) {
    if (c.pos() >= end) c.fail("channel list runs past its attribute");
    const std::string name = c.name(255, "a channel name");
    if (name.empty()) break;
    if (end - c.pos() < 16) c.fail("channel " + name + " runs past its attribute");
    const std::uint32_t type = c.le32();
    c.skip(4);
    const std::int32_t xs = as_signed(c.le32()), ys = as_signed(c.le32());
    if (type > 2 || xs < 1 || ys < 1)
      c.fail("channel " + name + ": pixel type " + std::to_string(type) + ", sampling " + std::to_string(xs) + "x" +
             std::to_string(ys) + "; expected type 0..2 and sampling of at least 1");
  }
  if (c.pos() != end) c.fail("channel list ends before its attribute");
}

// A string vector: (int32 length, bytes) pairs filling the attribute exactly.
void check_string_vector(Cursor& c, std::uint32_t size) {
  std::uint64_t left = size;
  while (left > 0) {
    if (left < 4) c.fail("string vector runs past its attribute");
    const std::int32_t n = as_signed(c.le32());
    left -= 4;
    if (n < 0 || static_cast<std::uint64_t>(n) > left)
      c.fail("a string of the vector claims " + std::to_string(n) + " bytes, " + std::to_string(left) +
             " left in its attribute");
    c.skip(static_cast<std::uint64_t>(n));
    left -= static_cast<std::uint64_t>(n);
  }
}

// One attribute's value (its name, type and size already read and bounded by the file).
void read_attribute(Cursor& c, const std::string& name, const std::string& type, std::uint32_t size, ExrPart& part) {
  const auto fixed = fixed_sizes().find(type);
  if (fixed != fixed_sizes().end() && fixed->second != size)
    c.fail("attribute " + name + " of type " + type + " has " + std::to_string(size) + " bytes; expected " +
           std::to_string(fixed->second));
  if (type == "chlist") return check_channel_list(c, size);
  if (type == "stringvector") return check_string_vector(c, size);
  if (type == "preview") {  // width, height, then 4 bytes a pixel: OpenEXR allocates w x h x 4 first
    if (size < 8) c.fail("preview attribute of " + std::to_string(size) + " bytes; expected at least 8");
    const std::uint64_t w = c.le32(), h = c.le32();
    const std::uint64_t bytes = size - 8;
    if (w == 0 || h == 0 ? bytes != 0 : (w > bytes / 4 / h || w * h * 4 != bytes))
      c.fail("preview of " + std::to_string(w) + "x" + std::to_string(h) + " in " + std::to_string(size - 8) +
             " bytes; expected 4 bytes a pixel");
    return c.skip(size - 8);
  }
  if (name == "compression" && type == "compression") {
    part.compression = c.byte();
    if (part.compression > 9) c.fail("unknown compression " + std::to_string(part.compression));
    return;
  }
  if (name == "dataWindow" && type == "box2i") {
    const std::int64_t x0 = as_signed(c.le32()), y0 = as_signed(c.le32()), x1 = as_signed(c.le32()),
                       y1 = as_signed(c.le32());
    part.has_window = true;
    part.width = x1 - x0 + 1;
    part.height = y1 - y0 + 1;
    return;
  }
  if (name == "tiles" && type == "tiledesc") {
    part.has_tiles = true;
    part.tile_x = c.le32();
    part.tile_y = c.le32();
    const std::uint8_t mode = c.byte();
    part.level_mode = mode & 0x0f;
    part.rounding = mode >> 4;
    return;
  }
  if (name == "type" && type == "string") {
    part.type.resize(size);
    return c.read(part.type.data(), size);
  }
  if (name == "chunkCount" && type == "int") {
    part.chunk_count = as_signed(c.le32());
    return;
  }
  c.skip(size);
}

// One header: attributes up to the NUL that ends it.
ExrPart read_header(Cursor& c, std::size_t max_name) {
  ExrPart part;
  while (true) {
    const std::string name = c.name(max_name, "an attribute name");
    if (name.empty()) return part;
    const std::string type = c.name(max_name, "a type name");
    if (type.empty()) c.fail("attribute " + name + " has no type name");
    const std::uint32_t size = c.le32();
    if (size > c.left())
      c.fail("attribute " + name + " (" + type + ") claims " + std::to_string(size) + " bytes, only " +
             std::to_string(c.left()) + " left in the file");
    read_attribute(c, name, type, size, part);
  }
}

// Scan lines a chunk holds, by compression (OpenEXR's ImfCompression.h order).
std::int64_t lines_per_chunk(int compression) {
  static const int lines[] = {1, 1, 1, 16, 32, 16, 32, 32, 32, 256};
  return lines[compression];
}

std::uint64_t level_size(std::int64_t full, int level, int rounding) {
  const std::uint64_t f = static_cast<std::uint64_t>(full);
  const std::uint64_t s = rounding ? (f + (1ull << level) - 1) >> level : f >> level;
  return std::max<std::uint64_t>(s, 1);
}

int level_count(std::int64_t full, int rounding) {
  int levels = 1;
  while (level_size(full, levels - 1, rounding) > 1) ++levels;
  return levels;
}

// The chunks a part's offset table lists (saturating far above any file's size).
std::uint64_t chunk_count(const ExrPart& p, bool tiled) {
  if (!tiled)
    return static_cast<std::uint64_t>((p.height + lines_per_chunk(p.compression) - 1) / lines_per_chunk(p.compression));
  auto tiles = [&](int lx, int ly) {
    return ((level_size(p.width, lx, p.rounding) + p.tile_x - 1) / p.tile_x) *
           ((level_size(p.height, ly, p.rounding) + p.tile_y - 1) / p.tile_y);
  };
  std::uint64_t n = 0;
  const int nx = level_count(p.width, p.rounding), ny = level_count(p.height, p.rounding);
  if (p.level_mode == 0) return tiles(0, 0);
  if (p.level_mode == 1)
    for (int l = 0; l < std::max(nx, ny); ++l) n += tiles(std::min(l, nx - 1), std::min(l, ny - 1));
  else
    for (int ly = 0; ly < ny; ++ly)
      for (int lx = 0; lx < nx; ++lx) n += tiles(lx, ly);
  return n;
}

// The claims of one part, given the file's flags; returns its chunk count.
std::uint64_t check_part(Cursor& c, const ExrPart& p, bool multipart, bool tiled_flag, long long max_pixels) {
  if (p.type.rfind("deep", 0) == 0) c.fail("a deep EXR part (" + p.type + "); expected flat image data");
  if (!p.has_window || p.compression < 0)
    c.fail("a header without dataWindow or compression; expected both (every EXR part has them)");
  if (p.width < 1 || p.height < 1 || p.width > max_pixels / p.height)  // each up to 2^32: no product
    c.fail("the data window claims " + std::to_string(p.width) + "x" + std::to_string(p.height) +
           (p.width < 1 || p.height < 1 ? "; expected at least 1x1"
                                        : ", more than " + limit_text("image_pixels", max_pixels)));
  const bool tiled = multipart ? p.type == "tiledimage" : tiled_flag;  // a scan-line part ignores tiles
  if (tiled && !p.has_tiles) c.fail("a tiled part without a tiles attribute; expected one");
  if (tiled && (p.tile_x < 1 || p.tile_y < 1 || p.level_mode > 2 || p.rounding > 1))
    c.fail("tiles of " + std::to_string(p.tile_x) + "x" + std::to_string(p.tile_y) + ", level mode " +
           std::to_string(p.level_mode) + "; expected at least 1x1 and mode 0..2");
  if (!multipart) return chunk_count(p, tiled);
  if (p.chunk_count < 0) c.fail("a part without a chunkCount; expected one in every part of a multi-part file");
  return static_cast<std::uint64_t>(p.chunk_count);
}

void check_exr(Cursor& c, long long max_pixels) {
  c.skip(4);  // the magic
  const std::uint32_t version = c.le32();
  const std::uint32_t known = 0xff | kTiledFlag | kLongNamesFlag | kNonImageFlag | kMultipartFlag;
  if ((version & 0xff) != 2 || (version & ~known) != 0)
    c.fail("EXR version field " + std::to_string(version) + "; expected version 2 with known flags");
  if (version & kNonImageFlag) c.fail("a deep (non-image) EXR; expected flat image data");
  const bool multipart = version & kMultipartFlag;
  const std::size_t max_name = version & kLongNamesFlag ? 255 : 31;
  // A multi-part file: headers until an empty one (a lone NUL) ends the list.
  std::vector<ExrPart> parts{read_header(c, max_name)};
  while (multipart && c.next_is_not_nul()) parts.push_back(read_header(c, max_name));
  if (multipart) c.skip(1);
  std::uint64_t chunks = 0;
  for (const ExrPart& p : parts) chunks += check_part(c, p, multipart, version & kTiledFlag, max_pixels);
  if (chunks > c.left() / 8)
    c.fail(std::to_string(chunks) + " chunks, whose offset table needs " + std::to_string(chunks) +
           " x 8 bytes; only " + std::to_string(c.left()) + " left in the file");
}

// ---- PNG ----

constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
constexpr std::uint64_t kDeflateMaxRatio = 1032;  // 258 bytes from 2 bits: a length code and a distance code

std::uint32_t be32(const unsigned char* b) {
  return static_cast<std::uint32_t>(b[0]) << 24 | b[1] << 16 | b[2] << 8 | b[3];
}

void check_png(Cursor& c, std::uint64_t file_size, long long max_pixels) {
  unsigned char head[8 + 8 + 13];
  c.read(head, sizeof(head));  // signature, IHDR length and type, IHDR data
  if (be32(head + 8) != 13 || std::memcmp(head + 12, "IHDR", 4) != 0) return;  // libpng reports it
  const std::uint64_t w = be32(head + 16), h = be32(head + 20);
  const int depth = head[24], colour = head[25];
  const int samples = colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
  if (w == 0 || h == 0 || w > static_cast<std::uint64_t>(max_pixels) / h) return;  // image_size_problem says why
  const std::uint64_t row = (w * static_cast<std::uint64_t>(depth * samples) + 7) / 8;
  const std::uint64_t pixels = h * row;
  if (pixels / kDeflateMaxRatio > file_size)
    c.fail("claims " + std::to_string(w) + "x" + std::to_string(h) + " pixels of " + std::to_string(depth * samples) +
           " bits, " + std::to_string(pixels) + " bytes inflated, more than deflate can make of the file's " +
           std::to_string(file_size) + " bytes (at most 1032 from one); expected a complete file");
}

}  // namespace

void check_image_claims(const std::filesystem::path& path, long long max_pixels) {
  std::error_code ec;
  const std::uint64_t size = std::filesystem::file_size(path, ec);
  if (ec || size < 8) return;
  Cursor c(path, size);
  if (!c.open()) return;
  c.set_file(path.string());
  unsigned char magic[8];
  {
    std::ifstream in(path, std::ios::binary);
    in.read(reinterpret_cast<char*>(magic), 8);
    if (!in) return;
  }
  if ((magic[0] | magic[1] << 8 | magic[2] << 16 | static_cast<std::uint32_t>(magic[3]) << 24) == kExrMagic)
    return check_exr(c, max_pixels);
  if (std::memcmp(magic, kPngSignature, 8) == 0 && size >= 8 + 8 + 13) return check_png(c, size, max_pixels);
}

}  // namespace pv
