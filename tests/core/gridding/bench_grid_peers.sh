#!/bin/sh
# Whole commands on one processed dive: `auvmag grid` against its peers on the same points
# (the usable samples of the field, projected to the grid's UTM zone) and the same grid
# (extent and cell count read back from ours): `gdal_grid -a linear` and, with --gmt,
# `gmt blockmedian | gmt surface`. Prints wall and CPU seconds and peak resident memory of
# each, and the peers' wall time over ours.
#   bench_grid_peers.sh AUVMAG PROCESSED.csv CELL_M WORKDIR [--gmt] [-- more `auvmag grid` options]
set -eu
auvmag=$1 processed=$2 cell=$3 work=$4
shift 4
gmt=no
if [ "${1:-}" = --gmt ]; then gmt=yes; shift; fi
[ "${1:-}" = -- ] && shift
mkdir -p "$work"

timed() {  # label, command...: runs it, appends "label wall cpu rss_MB" to $work/times
  label=$1
  shift
  /usr/bin/time -f "%e %U %S %M" -o "$work/time.txt" "$@" > "$work/$label.log" 2>&1
  read -r wall user sys rss_kB < "$work/time.txt"
  echo "$label $wall $(echo "$user + $sys" | bc) $((rss_kB / 1024))" >> "$work/times"
}

: > "$work/times"
timed auvmag "$auvmag" grid "$processed" --cell "$cell" --out "$work/ours.tif" "$@"

# The grid's frame, and its zone as EPSG, from our GeoTIFF.
frame=$(gdalinfo -json "$work/ours.tif" | python3 -c '
import json, sys
j = json.load(sys.stdin)
cols, rows = j["size"]
west, cell, _, north, _, _ = j["geoTransform"]
epsg = j["coordinateSystem"]["wkt"].rsplit("ID[\"EPSG\",", 1)[1].split("]")[0]
print(west, west + cols * cell, north - rows * cell, north, cols, rows, epsg)')
set -- $frame
west=$1 east=$2 south=$3 north=$4 cols=$5 rows=$6 epsg=$7

# The same points as ours: every row with a position and a value (not timed).
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) c[$i] = i; next }
         $c["lat"] != "" && $c["lon"] != "" && $c["anomaly"] != "" {
           print $c["lon"], $c["lat"], $c["anomaly"] }' "$processed" |
  gdaltransform -s_srs EPSG:4326 -t_srs "EPSG:$epsg" |
  awk 'BEGIN { print "x,y,z" } { printf "%.3f,%.3f,%s\n", $1, $2, $3 }' > "$work/points.csv"
cat > "$work/points.vrt" <<VRT
<OGRVRTDataSource><OGRVRTLayer name="points">
<SrcDataSource>$work/points.csv</SrcDataSource><SrcLayer>points</SrcLayer>
<GeometryType>wkbPoint</GeometryType>
<GeometryField encoding="PointFromColumns" x="x" y="y" z="z"/>
</OGRVRTLayer></OGRVRTDataSource>
VRT

timed gdal_grid gdal_grid -q -a linear:radius=0:nodata=-99999 -ot Float32 -of GTiff -l points \
  -txe "$west" "$east" -tye "$north" "$south" -outsize "$cols" "$rows" \
  "$work/points.vrt" "$work/gdal_linear.tif"
if [ "$gmt" = yes ]; then
  region="-R$west/$east/$south/$north"
  tail -n +2 "$work/points.csv" | tr , ' ' > "$work/points.xyz"
  timed gmt_blockmedian_surface sh -c "cd '$work' && gmt blockmedian '$work/points.xyz' $region -I$cell -r |
    gmt surface $region -I$cell -r -T0.25 -G'$work/gmt_surface.nc'"
fi

echo "$(wc -l < "$work/points.csv") points - 1 header, grid $cols x $rows cells of $cell m"
awk '{ printf "%-24s wall %8.2f s  cpu %8.2f s  rss %6d MB\n", $1, $2, $3, $4 }' "$work/times"
awk 'NR == 1 { ours = $2; next } { printf "%-24s / auvmag grid: %.2fx\n", $1, $2 / ours }' \
  "$work/times"
