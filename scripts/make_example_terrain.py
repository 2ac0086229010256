#!/usr/bin/env python3
"""Writes examples/terrain_ridge_dem.tif, the synthetic elevation raster of
examples/terrain_ridge.toml (docs/terrain.md): not a survey of any place.

A GeoTIFF in WGS-84 latitude and longitude (EPSG:4326), 1 arc-second pixels (about 31 m north,
25 m east at 35.7° N, an SRTM tile's spacing), 361 × 361 pixels (0.1° square, ~9 km × 11 km)
centred on the example's site at 35.70° N, 117.70° W (a desert test range's latitude). Heights
in metres, 16-bit integers, DEFLATE-compressed (~100 kB): a plain at 700 m with gentle
undulations and one ridge, 230 m high and 300 m wide at its base, running north–south 1.2 km
west of the site, between the western aircraft's orbit and the target.

    /usr/bin/python3 scripts/make_example_terrain.py [OUT.tif]

Deterministic (no random numbers): running it again writes the same heights.
"""
from __future__ import annotations

import math
import pathlib
import sys

from osgeo import gdal, osr

SITE_LAT_DEG, SITE_LON_DEG = 35.70, -117.70
PIXEL_DEG = 1.0 / 3600.0
SIZE = 361
RIDGE_EAST_M, RIDGE_HEIGHT_M, RIDGE_HALF_WIDTH_M = -1200.0, 230.0, 150.0


def height_m(east_m: float, north_m: float) -> float:
    plain = 700.0 + 12.0 * math.sin(east_m / 900.0) * math.cos(north_m / 1300.0)
    ridge = RIDGE_HEIGHT_M * max(0.0, 1.0 - abs(east_m - RIDGE_EAST_M) / RIDGE_HALF_WIDTH_M)
    return plain + ridge


def main(out: pathlib.Path) -> None:
    gdal.UseExceptions()
    driver = gdal.GetDriverByName("GTiff")
    dataset = driver.Create(str(out), SIZE, SIZE, 1, gdal.GDT_Int16,
                            options=["COMPRESS=DEFLATE", "PREDICTOR=2"])
    west = SITE_LON_DEG - (SIZE // 2 + 0.5) * PIXEL_DEG
    north = SITE_LAT_DEG + (SIZE // 2 + 0.5) * PIXEL_DEG
    dataset.SetGeoTransform((west, PIXEL_DEG, 0.0, north, 0.0, -PIXEL_DEG))
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    dataset.SetProjection(srs.ExportToWkt())
    # Metres per degree on the WGS-84 ellipsoid at the site (meridian and parallel radii).
    a, f = 6378137.0, 1.0 / 298.257223563
    e2 = f * (2.0 - f)
    phi = math.radians(SITE_LAT_DEG)
    w = math.sqrt(1.0 - e2 * math.sin(phi) ** 2)
    north_per_deg = math.radians(1.0) * a * (1.0 - e2) / w ** 3
    east_per_deg = math.radians(1.0) * a * math.cos(phi) / w
    band = dataset.GetRasterBand(1)
    rows = []
    for j in range(SIZE):
        lat = north - (j + 0.5) * PIXEL_DEG
        row = []
        for i in range(SIZE):
            lon = west + (i + 0.5) * PIXEL_DEG
            row.append(round(height_m((lon - SITE_LON_DEG) * east_per_deg,
                                      (lat - SITE_LAT_DEG) * north_per_deg)))
        rows.append(row)
    import array
    band.WriteRaster(0, 0, SIZE, SIZE, array.array("h", [h for row in rows for h in row]).tobytes())
    band.SetDescription("synthetic elevation (scripts/make_example_terrain.py), metres")
    dataset.SetMetadataItem("SOURCE", "synthetic: scripts/make_example_terrain.py, not a survey")
    dataset.FlushCache()
    dataset = None


if __name__ == "__main__":
    root = pathlib.Path(__file__).resolve().parents[1]
    main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "examples" / "terrain_ridge_dem.tif")
