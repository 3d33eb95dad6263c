#!/usr/bin/env bash
# The default scene's DEM: Debian's python-matplotlib-data ships
# sample_data/jacksboro_fault_dem.npz (3 arc-second DEM of the Jacksboro area,
# Tennessee, int16 elevations in metres, lon/lat WGS 84). An .npz is a zip of
# .npy files; this script reads the .npy headers with od, describes the raw
# int16 array to GDAL with a VRT and writes a GeoTIFF in EPSG:4326. No numpy.
#
#   scripts/default-scene.sh [OUT.tif]     (default: data/jacksboro.tif)
set -euo pipefail

npz=${LSPH_JACKSBORO_NPZ:-/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz}
out=${1:-data/jacksboro.tif}
say() { printf 'default-scene: %s\n' "$*" >&2; }

[ -r "$npz" ] || { say "$npz: not found (apt-get install python-matplotlib-data)"; exit 1; }
command -v unzip >/dev/null || { say "unzip: not found (apt-get install unzip)"; exit 1; }
command -v gdal_translate >/dev/null || { say "gdal_translate: not found (apt-get install gdal-bin)"; exit 1; }

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
unzip -q -o "$npz" elevation.npy xmin.npy xmax.npy ymin.npy ymax.npy -d "$tmp"

# .npy version 1: 6-byte magic, 2-byte version, little-endian uint16 header
# length, then a Python dict literal; the data follow.
hdr_len() { od -An -j 8 -N 2 -t u2 "$1" | tr -d ' '; }
header() { dd if="$1" bs=1 skip=10 count="$(hdr_len "$1")" 2>/dev/null; }
scalar() { od -An -j $((10 + $(hdr_len "$1"))) -N 8 -t f8 "$1" | tr -d ' '; }

elev="$tmp/elevation.npy"
h=$(header "$elev")
case "$h" in *"'descr': '<i2'"*"'fortran_order': False"*) ;; *)
  say "$npz: elevation.npy is not a C-ordered little-endian int16 array: $h"; exit 1 ;;
esac
shape=$(printf '%s' "$h" | sed -n "s/.*'shape': (\([0-9]*\), *\([0-9]*\)).*/\1 \2/p")
read -r rows cols <<<"$shape"
[ -n "${rows:-}" ] && [ -n "${cols:-}" ] || { say "$npz: cannot read the array shape from: $h"; exit 1; }
offset=$((10 + $(hdr_len "$elev")))

xmin=$(scalar "$tmp/xmin.npy"); xmax=$(scalar "$tmp/xmax.npy")
ymin=$(scalar "$tmp/ymin.npy"); ymax=$(scalar "$tmp/ymax.npy")
# The file's ymin/ymax keys are swapped; the extent is the cells' outer edges
# (width / columns equals the stored dx), and row 0 is the north edge.
gt=$(awk -v x0="$xmin" -v x1="$xmax" -v y0="$ymin" -v y1="$ymax" -v nc="$cols" -v nr="$rows" 'BEGIN {
  if (y0 > y1) { t = y0; y0 = y1; y1 = t }
  printf "%.15g, %.15g, 0, %.15g, 0, %.15g", x0, (x1 - x0) / nc, y1, -(y1 - y0) / nr }')

cat > "$tmp/dem.vrt" <<VRT
<VRTDataset rasterXSize="$cols" rasterYSize="$rows">
  <SRS>EPSG:4326</SRS>
  <GeoTransform>$gt</GeoTransform>
  <VRTRasterBand dataType="Int16" band="1" subClass="VRTRawRasterBand">
    <SourceFilename relativetoVRT="1">elevation.npy</SourceFilename>
    <ImageOffset>$offset</ImageOffset>
    <PixelOffset>2</PixelOffset>
    <LineOffset>$((2 * cols))</LineOffset>
    <ByteOrder>LSB</ByteOrder>
  </VRTRasterBand>
</VRTDataset>
VRT

mkdir -p "$(dirname "$out")"
gdal_translate -q -of GTiff -co COMPRESS=DEFLATE "$tmp/dem.vrt" "$tmp/dem.tif"
mv "$tmp/dem.tif" "$out"
say "wrote $out ($cols x $rows cells, EPSG:4326, from $npz)"
