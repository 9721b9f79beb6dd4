#!/usr/bin/env bash
# Writes the bad inputs that are binary or made from polyview's own output into OUT_DIR (the
# build folder): a PNG claiming 100000x100000, truncated PNG/EXR/PLY/GLB/gzip files, manifests.
# Also what git cannot hold: a FIFO, a folder named manifest.json, a 300 KB scene of 10,000 keys.
# Usage: make_bad_inputs.sh POLYVIEW SOURCE_DIR OUT_DIR
set -euo pipefail
polyview="$1" src="$2" out="$3"
rm -rf "$out" && mkdir -p "$out"

# Bytes from hex text ("89 50 4e 47").
bytes() { for h in $*; do printf "\\x$h"; done; }
be32() { printf '%08x' "$1" | sed 's/../& /g'; }
# A PNG chunk: length, type, data, CRC-32 of type + data (gzip's trailer holds the CRC, little-endian).
chunk() {
  local type="$1" data_hex="$2" crc
  crc=$( { printf '%s' "$type"; bytes $data_hex; } | gzip -c | tail -c 8 | head -c 4 | od -An -tx1)
  bytes $(be32 $(( $(wc -w <<<"$data_hex") ))); printf '%s' "$type"; bytes $data_hex
  bytes $(echo $crc | awk '{print $4, $3, $2, $1}')
}
# A PNG whose IHDR claims WIDTH x HEIGHT RGBA 8-bit, with one tiny IDAT.
png_claiming() {
  bytes 89 50 4e 47 0d 0a 1a 0a
  chunk IHDR "$(be32 "$1") $(be32 "$2") 08 06 00 00 00"
  chunk IDAT "78 9c 63 00 00 00 01 00 01"
  chunk IEND ""
}
png_claiming 100000 100000 > "$out/huge.png"
png_claiming 0 48 > "$out/zero_width.png"

# Real images from polyview, then cut short.
"$polyview" render "$src/scenes/good.json" -o "$out/good.png" > /dev/null
"$polyview" render "$src/scenes/good.json" -o "$out/good.exr" > /dev/null
"$polyview" render "$src/scenes/good.json" -D /output/width=96 -o "$out/good_96.png" > /dev/null
"$polyview" render "$src/scenes/good.json" -D /output/width=128 -D /output/height=64 -o "$out/pano.png" > /dev/null
rm -f "$out"/*.record.json
head -c 600 "$out/good.png" > "$out/truncated.png"
head -c 2000 "$out/good.exr" > "$out/truncated.exr"
head -c 400 "$out/good.exr" > "$out/truncated_header.exr"
printf 'not an image at all\n' > "$out/text.png"

# A binary PLY cut in the middle of its second vertex row (3 floats = 12 bytes a row).
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n'
  printf 'property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n'
  head -c 18 /dev/zero; } > "$out/ply_binary_truncated.ply"
# A gzip PLY cut short, and a GLB cut inside its binary chunk.
gzip -c "$src/meshes/ply_index_out_of_range.ply" | head -c 40 > "$out/truncated.ply.gz"
# A binary STL whose 80-byte header and count claim 1000 triangles, with one only.
{ head -c 80 /dev/zero; bytes e8 03 00 00; head -c 50 /dev/zero; } > "$out/stl_binary_truncated.stl"
# A GLB cut inside its binary chunk: the JSON chunk of a real one, then only part of the data.
glb="${POLYVIEW_DATA:-${XDG_CACHE_HOME:-$HOME/.cache}/polyview-data}/assimp/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb"
if [ -f "$glb" ]; then
  json_length=$(od -An -tu4 -j 12 -N 4 "$glb" | tr -d ' ')
  head -c $((20 + json_length + 8 + 100)) "$glb" > "$out/glb_truncated.glb"
fi

# Object movies: each committed manifest with the views' images (64x48 RGBA, one 96x48, the huge
# header) beside it.
for dir in "$src"/manifests/*/; do
  case_dir="$out/manifests/$(basename "$dir")"
  mkdir -p "$case_dir" && cp "$dir/manifest.json" "$case_dir/"
  cp "$out/good.png" "$case_dir/a.png" && cp "$out/good.png" "$case_dir/b.png"
  cp "$out/good_96.png" "$case_dir/wide.png" && cp "$out/huge.png" "$case_dir/huge.png"
done

# Memory (issue 18): small files whose claims cost gigabytes before they were refused.
# A 10 MiB .ply.gz inflating to 10 GiB: a PLY header and 64 MiB of zeros, then 159 more members
# of 64 MiB of zeros (gzip(1) reads concatenated members as one stream, and so does polyview).
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n'
  printf 'property float z\nend_header\n'; head -c $((64 << 20)) /dev/zero; } | gzip -9 -n > "$out/bomb.ply.gz"
head -c $((64 << 20)) /dev/zero | gzip -9 -n > "$out/zeros.gz"
for _ in $(seq 159); do cat "$out/zeros.gz"; done >> "$out/bomb.ply.gz"
rm "$out/zeros.gz"

# png_zeros W H FILE: a black 8-bit grey PNG, deflated as far as it goes (1030:1). Its zlib stream
# is gzip's deflate data (between the 10-byte header and the 8-byte trailer) between a zlib
# header and the Adler-32 of the rows, which for n zero bytes is (n mod 65521) << 16 | 1.
png_zeros() {  # (not w, h: bytes() loops over h)
  local width="$1" height="$2" file="$3" n=$(( $2 * ($1 + 1) )) size
  head -c "$n" /dev/zero | gzip -9 -n > "$file.gz"
  size=$(stat -c %s "$file.gz")
  { printf 'IDAT'; bytes 78 da; tail -c +11 "$file.gz" | head -c $((size - 18)); bytes $(be32 $(( (n % 65521) << 16 | 1 ))); } > "$file.idat"
  { bytes 89 50 4e 47 0d 0a 1a 0a; chunk IHDR "$(be32 "$width") $(be32 "$height") 08 00 00 00 00"
    bytes $(be32 $(( $(stat -c %s "$file.idat") - 4 ))); cat "$file.idat"
    bytes $(gzip -c < "$file.idat" | tail -c 8 | head -c 4 | od -An -tx1 | awk '{print $4, $3, $2, $1}')
    chunk IEND ""; } > "$file"
  rm "$file.gz" "$file.idat"
}
# 261 KB of 16384x16384 (a square "panorama": 5.5 GB decoded before its aspect was refused).
png_zeros 16384 16384 "$out/square_16384.png"
# A PNG whose IHDR claims 16384x16384 RGBA with one tiny IDAT: more than deflate makes of 100 bytes.
png_claiming 16384 16384 > "$out/claims_past_deflate.png"

# EXR headers (OpenEXR's file layout): magic, version 2, then attributes (name NUL, type NUL,
# 32-bit size, value); the header ends with a NUL. le32 writes a little-endian 32-bit number.
le32() { printf '%08x' "$1" | sed 's/\(..\)\(..\)\(..\)\(..\)/\4 \3 \2 \1/'; }
attr() { printf '%s\0%s\0' "$1" "$2"; bytes $(le32 "$3"); }  # name, type, size; the value follows
exr_attributes() {  # the required ones of a W x H scan-line image of one half channel R: $1 $2 = W-1 H-1
  attr channels chlist 19; printf 'R\0'; bytes 01 00 00 00 00 00 00 00 01 00 00 00 01 00 00 00 00
  attr compression compression 1; bytes 00
  attr dataWindow box2i 16; bytes 00 00 00 00 00 00 00 00 $(le32 "$1") $(le32 "$2")
  attr displayWindow box2i 16; bytes 00 00 00 00 00 00 00 00 $(le32 "$1") $(le32 "$2")
  attr lineOrder lineOrder 1; bytes 00
  attr pixelAspectRatio float 4; bytes 00 00 80 3f
  attr screenWindowCenter v2f 8; bytes 00 00 00 00 00 00 00 00
  attr screenWindowWidth float 4; bytes 00 00 80 3f
}
# 590 bytes whose "comments" string claims 1.9 GB (OpenEXR allocated it before the end of file).
{ bytes 76 2f 31 01 02 00 00 00; exr_attributes 63 47; attr comments string 1900000000; head -c 294 /dev/zero; } \
  > "$out/exr_string_claim.exr"
# A preview attribute of 8 bytes claiming 65535x65535 (OpenEXR allocates width x height x 4 first).
{ bytes 76 2f 31 01 02 00 00 00; exr_attributes 63 47; attr preview preview 8; bytes $(le32 65535) $(le32 65535)
  bytes 00; head -c 64 /dev/zero; } > "$out/exr_preview_claim.exr"
# 1x1 tiles over 16384x16384 (the tiled flag, 0x200): a 2 GiB offset table in a file of 400 bytes.
{ bytes 76 2f 31 01 02 02 00 00; exr_attributes 16383 16383; attr tiles tiledesc 9; bytes 01 00 00 00 01 00 00 00 00
  bytes 00; head -c 64 /dev/zero; } > "$out/exr_tile_table.exr"
# The deep (non-image) flag, 0x800: no polyview reader takes deep data.
{ bytes 76 2f 31 01 02 08 00 00; exr_attributes 63 47; bytes 00; head -c 64 /dev/zero; } > "$out/exr_deep.exr"

# 20,000 built-in meshes in one scene of 480 KB: 265 million vertices, each mesh within its limits.
{ printf '{"output": {"width": 64, "height": 48}, "meshes": ['
  for _ in $(seq 19999); do printf '{"procedural": "helix"},'; done
  printf '{"procedural": "helix"}]}\n'; } > "$out/many_meshes.json"

# Inputs that are not regular files: a FIFO as a mesh and as a view's image (reading either would
# block for ever), a folder where a manifest should be.
mkfifo "$out/fifo.ply" "$out/manifests/fifo_image/fifo.png"
mkdir -p "$out/manifests/manifest_is_directory/manifest.json"
# 10,000 animation keys (300 KB), the last one out of range: planning and validating every frame
# grew with frames x keys (75 s on a 2-core VM); now well within the suite's 10 s.
awk 'BEGIN {
  printf "{\"output\": {\"width\": 64, \"height\": 48}, \"meshes\": [{\"procedural\": \"sphere\"}],\n"
  printf " \"camera\": {\"eye\": [0, 0, 4], \"center\": [0, 0, 0], \"fov_y\": 40},\n"
  printf " \"animation\": {\"tracks\": [{\"target\": \"/camera/fov_y\", \"keys\": ["
  for (i = 0; i < 10000; i++) printf "%s{\"frame\": %d, \"value\": %d}", (i ? ", " : ""), i, (i == 9999 ? 500 : 30 + i % 20)
  print "]}]}}"
}' > "$out/many_keys.json"
# 10,000 tracks of one key each on the same value (the last one's steps out of range at the end):
# every track was evaluated at every frame, tracks x frames.
awk 'BEGIN {
  printf "{\"output\": {\"width\": 64, \"height\": 48}, \"meshes\": [{\"procedural\": \"sphere\"}],\n"
  printf " \"camera\": {\"eye\": [0, 0, 4], \"center\": [0, 0, 0], \"fov_y\": 40},\n \"animation\": {\"tracks\": ["
  for (i = 0; i < 9999; i++) printf "{\"target\": \"/camera/fov_y\", \"keys\": [{\"frame\": %d, \"value\": %d}]},\n", i, 30 + i % 20
  print "{\"target\": \"/camera/fov_y\", \"interpolation\": \"step\", \"keys\": [{\"frame\": 0, \"value\": 40}, {\"frame\": 9999, \"value\": 500}]}]}}"
}' > "$out/many_tracks.json"
