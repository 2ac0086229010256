"""[site] and [terrain] end to end through the CLI (docs/terrain.md).

Geodetic positions against an independent conversion, pyproj (WGS-84 geodetic EPSG:4979 to
geocentric EPSG:4978, then the east-north-up rotation written out here): the scenario's
latitude/longitude positions and trajectory.csv's lat/lon columns agree to 1 mm and 1e-9°, at
the equator, at 60° N and across the antimeridian. Terrain: rasters made here with GDAL (a
ridge, a valley, a cone; in latitude/longitude and in a projected UTM CRS); occluded{i} agrees
with an independent line of sight over the analytic surface wherever the answer is clear by
more than the raster's resolution; the info policy loses fewer epochs behind a ridge than gvf;
and bad input (missing or unreadable raster, a CRS GDAL cannot transform, a target outside the
raster, a latitude of 91°) gets one located line and exit 2.
"""
from __future__ import annotations

import csv
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

pyproj = pytest.importorskip("pyproj")
gdal = pytest.importorskip("osgeo.gdal")
osr = pytest.importorskip("osgeo.osr")

REPO = pathlib.Path(__file__).resolve().parents[2]


def _cli() -> pathlib.Path:
    if "STANDOFF_CLI" in os.environ:
        return pathlib.Path(os.environ["STANDOFF_CLI"])
    import standoff
    return pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"


pytestmark = pytest.mark.skipif(not _cli().exists(), reason="the standoff CLI is not built")

TO_ECEF = pyproj.Transformer.from_crs("EPSG:4979", "EPSG:4978", always_xy=True)


def enu(site, lat, lon, h):
    """East, north, up of (lat, lon, h) at the site: geocentric by pyproj, rotated here."""
    x0, y0, z0 = TO_ECEF.transform(site[1], site[0], site[2])
    x, y, z = TO_ECEF.transform(lon, lat, h)
    phi, lam = math.radians(site[0]), math.radians(site[1])
    d = np.array([x - x0, y - y0, z - z0])
    east = np.array([-math.sin(lam), math.cos(lam), 0.0])
    north = np.array([-math.sin(phi) * math.cos(lam), -math.sin(phi) * math.sin(lam), math.cos(phi)])
    up = np.array([math.cos(phi) * math.cos(lam), math.cos(phi) * math.sin(lam), math.sin(phi)])
    return float(east @ d), float(north @ d), float(up @ d)


def geodetic_of_local(site, x, y):
    """The (lat, lon) whose east/north at the site's height are (x, y): Newton on pyproj's
    forward conversion (independent of standoff's fixed point)."""
    lat, lon = site[0], site[1]
    for _ in range(8):
        e, n, _ = enu(site, lat, lon, site[2])
        step = 1e-6
        e_lat, n_lat, _ = enu(site, lat + step, lon, site[2])
        e_lon, n_lon, _ = enu(site, lat, lon + step, site[2])
        jacobian = np.array([[e_lat - e, e_lon - e], [n_lat - n, n_lon - n]]) / step
        delta = np.linalg.solve(jacobian, np.array([x - e, y - n]))
        lat, lon = lat + delta[0], lon + delta[1]
    return lat, ((lon + 180.0) % 360.0) - 180.0


def write(path: pathlib.Path, text: str) -> pathlib.Path:
    path.write_text(text)
    return path


def simulate(scenario: pathlib.Path, out: pathlib.Path, check=True):
    result = subprocess.run([str(_cli()), "simulate", str(scenario), "--out", str(out)],
                            capture_output=True, text=True, timeout=600)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def read_csv(path: pathlib.Path):
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    return {key: np.array([float(row[key]) for row in rows]) for key in rows[0]}


def site_toml(site, target, aircraft, extra=""):
    lines = [f"[site]\nlatitude_deg = {site[0]!r}\nlongitude_deg = {site[1]!r}\nheight_m = {site[2]!r}\n",
             extra,
             "[time]\nstep_s = 1.0\nsteps = 40\n",
             f"[target]\nposition_m = {{ latitude_deg = {target[0]!r}, longitude_deg = {target[1]!r} }}\n"
             "velocity_mps = [3, 4]\n"]
    for lat, lon in aircraft:
        lines.append(f"[[aircraft]]\nposition_m = {{ latitude_deg = {lat!r}, longitude_deg = {lon!r} }}\n"
                     "heading_rad = 0.5\naltitude_m = 300\n")
    lines.append('[policy]\nname = "gvf"\nstandoff_m = 300\nseparation_deg = 90\n')
    return "\n".join(lines)


@pytest.mark.parametrize("site, target, aircraft", [
    ((0.0, 0.0, 0.0), (0.0021, -0.0017), [(0.004, 0.003), (-0.003, 0.0035)]),
    ((60.0, 25.0, 150.0), (60.0031, 25.0042), [(60.008, 25.01), (59.995, 24.99)]),
    # across the antimeridian: the site east of it, the target and one aircraft west of it
    ((-16.5, 179.995, 20.0), (-16.501, -179.997), [(-16.495, -179.993), (-16.506, 179.99)]),
])
def test_geodetic_positions_and_the_trajectory_s_latitudes_agree_with_pyproj(tmp_path, site, target, aircraft):
    scenario = write(tmp_path / "s.toml", site_toml(site, target, aircraft))
    simulate(scenario, tmp_path / "out")
    run = json.loads((tmp_path / "out" / "run.json").read_text())
    assert run["scenario"]["site"] == {"latitude_deg": site[0], "longitude_deg": site[1], "height_m": site[2]}
    # The positions given as latitude and longitude: east and north at the site's height.
    for (lat, lon), position in [(target, run["scenario"]["target"]["position_m"])] + \
            list(zip(aircraft, [a["position_m"] for a in run["scenario"]["aircraft"]])):
        e, n, _ = enu(site, lat, lon, site[2])
        assert abs(position[0] - e) < 1e-3 and abs(position[1] - n) < 1e-3, (lat, lon, position, e, n)
    table = read_csv(tmp_path / "out" / "trajectory.csv")
    for x_key, y_key, lat_key, lon_key in [("x1_m", "y1_m", "lat1_deg", "lon1_deg"),
                                           ("x2_m", "y2_m", "lat2_deg", "lon2_deg"),
                                           ("target_x_m", "target_y_m", "target_lat_deg", "target_lon_deg")]:
        for k in (0, 17, len(table["k"]) - 1):
            lat, lon = geodetic_of_local(site, table[x_key][k], table[y_key][k])
            assert abs(table[lat_key][k] - lat) < 1e-9
            dlon = ((table[lon_key][k] - lon + 180.0) % 360.0) - 180.0
            assert abs(dlon) < 1e-9
            assert -180.0 <= table[lon_key][k] < 180.0
            e, n, _ = enu(site, table[lat_key][k], table[lon_key][k], site[2])
            assert abs(e - table[x_key][k]) < 1e-3 and abs(n - table[y_key][k]) < 1e-3


# ---- terrain ------------------------------------------------------------------------------

SITE = (35.2, -116.8, 600.0)
UTM = 32611  # UTM zone 11 N (WGS-84), which holds the site


def make_raster(path: pathlib.Path, surface, projected: bool, half_size_m=4000.0, pixel_m=20.0,
                data_type=gdal.GDT_Float32):
    """A GeoTIFF of surface(east_m, north_m) around SITE, in EPSG:4326 or in UTM 11 N; heights at
    pixel centres, from the local east/north of each pixel centre (pyproj)."""
    gdal.UseExceptions()
    srs = osr.SpatialReference()
    if projected:
        srs.ImportFromEPSG(UTM)
        to_utm = pyproj.Transformer.from_crs("EPSG:4326", f"EPSG:{UTM}", always_xy=True)
        from_utm = pyproj.Transformer.from_crs(f"EPSG:{UTM}", "EPSG:4326", always_xy=True)
        cx, cy = to_utm.transform(SITE[1], SITE[0])
        size = int(2 * half_size_m / pixel_m)
        west, north, dx, dy = cx - half_size_m, cy + half_size_m, pixel_m, pixel_m
        def centre(i, j):
            lon, lat = from_utm.transform(west + (i + 0.5) * dx, north - (j + 0.5) * dy)
            return lat, lon
    else:
        srs.ImportFromEPSG(4326)
        dlat = pixel_m / 110900.0
        dlon = pixel_m / (111320.0 * math.cos(math.radians(SITE[0])))
        size = int(2 * half_size_m / pixel_m)
        west, north = SITE[1] - size / 2 * dlon, SITE[0] + size / 2 * dlat
        dx, dy = dlon, dlat
        def centre(i, j):
            return north - (j + 0.5) * dy, west + (i + 0.5) * dx
    dataset = gdal.GetDriverByName("GTiff").Create(str(path), size, size, 1, data_type)
    dataset.SetGeoTransform((west, dx, 0.0, north, 0.0, -dy))
    dataset.SetProjection(srs.ExportToWkt())
    heights = np.zeros((size, size))
    for j in range(size):
        for i in range(size):
            lat, lon = centre(i, j)
            e, n, _ = enu(SITE, lat, lon, SITE[2])
            heights[j, i] = surface(e, n)
    dataset.GetRasterBand(1).WriteArray(heights)
    dataset.FlushCache()
    return path


def terrain_scenario(tmp_path, raster, policy="gvf", steps=300, extra_policy="", target_xy=(0.0, 0.0),
                     altitude=950.0, standoff=1500.0):
    return write(tmp_path / f"t_{policy}.toml", f"""
[site]
latitude_deg = {SITE[0]}
longitude_deg = {SITE[1]}
height_m = {SITE[2]}

[terrain]
elevation_file = "{raster.name}"

[time]
step_s = 1.0
steps = {steps}

[target]
position_m = [{target_xy[0]}, {target_xy[1]}]
velocity_mps = [0, 0]
on_ground = true

[[aircraft]]
start = {{ on_orbit = true, polar_angle_deg = 150 }}
altitude_m = {altitude}
speed_limits_mps = [15, 30]
nominal_speed_mps = 20

[[aircraft]]
start = {{ on_orbit = true, polar_angle_deg = 60 }}
altitude_m = {altitude}
speed_limits_mps = [15, 30]
nominal_speed_mps = 20

[policy]
name = "{policy}"
standoff_m = {standoff}
separation_deg = 90
{extra_policy}

[sensor]
range_sigma_m = 20
bearing_sigma_deg = 1.0

[estimation]
target_model = "static"
""")


def ridge(e, n):
    return 600.0 + 250.0 * max(0.0, 1.0 - abs(e + 1000.0) / 250.0)


def valley(e, n):
    # a trench along north-south, 600 m wide and 200 m deep, the target on its floor: seen from
    # along the trench, hidden from across it
    return 600.0 + 200.0 * min(1.0, abs(e) / 300.0)


def cone(e, n):
    return 600.0 + max(0.0, 260.0 * (1.0 - math.hypot(e - 900.0, n - 300.0) / 500.0))


def independent_occlusion(surface, table, i, margin_m):
    """+1 blocked, -1 clear, 0 too close to call, per row, by a dense march over the analytic
    surface (curvature included as the docs define it)."""
    out = []
    for k in range(len(table["k"])):
        a = np.array([table[f"x{i}_m"][k], table[f"y{i}_m"][k], table[f"height{i}_m"][k]])
        b = np.array([table["target_x_m"][k], table["target_y_m"][k], table["target_height_m"][k]])
        d = math.hypot(*(b - a)[:2])
        worst = -math.inf
        for t in np.linspace(0.02, 0.98, 400):
            if d * t < 25.0 or d * (1 - t) < 25.0:
                continue
            p = a + t * (b - a)
            line = p[2] - t * (1 - t) * d * d / (2 * 6371008.8)
            worst = max(worst, surface(p[0], p[1]) - line)
        out.append(0 if abs(worst) < margin_m else (1 if worst > 0 else -1))
    return np.array(out)


@pytest.mark.parametrize("name, surface, projected", [
    ("ridge_geographic", ridge, False), ("ridge_utm", ridge, True),
    ("valley_utm", valley, True), ("cone_geographic", cone, False)])
def test_occlusion_agrees_with_an_independent_line_of_sight(tmp_path, name, surface, projected):
    raster = make_raster(tmp_path / f"{name}.tif", surface, projected)
    altitude = 1000.0 if surface is valley else 950.0
    simulate(terrain_scenario(tmp_path, raster, altitude=altitude), tmp_path / "out")
    table = read_csv(tmp_path / "out" / "trajectory.csv")
    run = json.loads((tmp_path / "out" / "run.json").read_text())
    # The target on the ground: its height is the surface's, to within what a 20 m raster keeps
    # of a kink under it (the valley's floor: slope 2/3 over half a pixel and the grid's own
    # half cell, 13 m; the others are flat there).
    assert abs(table["target_height_m"][0] - surface(0.0, 0.0)) < (14.0 if surface is valley else 0.5)
    for i in (1, 2):
        # The raster's pixels are 20 m: its bilinear surface differs from the analytic one by up
        # to slope × 20 m near a crest (1 m/m for the ridge); answers within that are not called.
        expected = independent_occlusion(surface, table, i, margin_m=25.0)
        occluded = table[f"occluded{i}"]
        called = expected != 0
        assert np.all((occluded[called] == 1) == (expected[called] == 1)), name
        assert np.all(table[f"measured{i}"][occluded == 1] == 0)
        lost = run["summary"]["visibility"]["aircraft"][i - 1]["occluded_by_terrain_epochs"]
        assert lost == int(occluded[1:].sum())
    total = table["occluded1"][1:].sum() + table["occluded2"][1:].sum()
    assert 0 < total < 2 * (len(table["k"]) - 1), name  # something hidden, not everything
    assert any("to the terrain" in w for w in run["warnings"])


def test_info_plans_around_a_ridge(tmp_path):
    """One ridge west of a target: info (which predicts each candidate's line of sight) loses
    fewer epochs behind it than gvf, and its bound is smaller."""
    raster = make_raster(tmp_path / "ridge.tif", ridge, False, half_size_m=4500.0, pixel_m=30.0)
    counts, rho = {}, {}
    for policy, extra in [("gvf", ""), ("info", "horizon_steps = 30\nspeed_choices = 5\nradius_choices = 3")]:
        out = tmp_path / policy
        simulate(terrain_scenario(tmp_path, raster, policy=policy, steps=240, extra_policy=extra), out)
        table = read_csv(out / "trajectory.csv")
        counts[policy] = table["occluded1"][1:].sum() + table["occluded2"][1:].sum()
        rho[policy] = read_csv(out / "information.csv")["rho_max_m"][-1]
    assert counts["gvf"] > 0
    assert counts["info"] < counts["gvf"], counts
    assert rho["info"] < rho["gvf"], rho


# ---- bad input ----------------------------------------------------------------------------

def refused(tmp_path, scenario, *words):
    result = simulate(scenario, tmp_path / "out_bad", check=False)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert str(scenario) in lines[0]  # located: the scenario file (and its line:column)
    for word in words:
        assert word in lines[0], lines[0]
    return lines[0]


def test_bad_input_gets_one_located_line_and_exit_2(tmp_path):
    raster = make_raster(tmp_path / "ok.tif", ridge, False, half_size_m=1500.0, pixel_m=50.0)
    # a missing raster
    missing = terrain_scenario(tmp_path, tmp_path / "missing.tif")
    refused(tmp_path, missing, "terrain.elevation_file", "does not exist")
    # an unreadable one (text, not a raster)
    (tmp_path / "text.tif").write_text("not a raster\n")
    refused(tmp_path, terrain_scenario(tmp_path, tmp_path / "text.tif"), "GDAL cannot read it")
    # a CRS GDAL cannot transform to WGS-84: an engineering (local) CRS
    local = tmp_path / "local.tif"
    dataset = gdal.GetDriverByName("GTiff").Create(str(local), 50, 50, 1, gdal.GDT_Float32)
    dataset.SetGeoTransform((0.0, 10.0, 0.0, 500.0, 0.0, -10.0))
    dataset.SetProjection('LOCAL_CS["site grid",UNIT["metre",1],AXIS["Easting",EAST],AXIS["Northing",NORTH]]')
    dataset.GetRasterBand(1).WriteArray(np.zeros((50, 50)))
    dataset = None
    refused(tmp_path, terrain_scenario(tmp_path, local), "cannot transform")
    # a target (and its area) outside the raster
    refused(tmp_path, terrain_scenario(tmp_path, raster, target_xy=(20000.0, 0.0)),
            "does not cover the area the run needs")
    # a latitude of 91°
    bad_site = write(tmp_path / "lat.toml", site_toml((91.0, 0.0, 0.0), (0.001, 0.001), [(0.002, 0.0)]))
    line = refused(tmp_path, bad_site, "site.latitude_deg", "[-90, 90]")
    assert ":2:" in line  # the line of latitude_deg
    # a geodetic position without a [site]
    no_site = write(tmp_path / "nosite.toml", site_toml((10.0, 0.0, 0.0), (10.001, 0.001), [(10.002, 0.0)])
                    .split("\n", 4)[4])
    refused(tmp_path, no_site, "target.position_m", "needs a [site]")


def test_the_example_loses_the_target_behind_its_ridge(tmp_path):
    out = tmp_path / "example"
    simulate(REPO / "examples" / "terrain_ridge.toml", out)
    table = read_csv(out / "trajectory.csv")
    assert table["occluded1"][1:].sum() > 0 or table["occluded2"][1:].sum() > 0
    assert (REPO / "examples" / "terrain_ridge_dem.tif").stat().st_size < 300_000


def test_the_example_runs_from_python_too():
    standoff = pytest.importorskip("standoff")
    if not standoff.HAVE_CORE:
        pytest.skip("standoff._core not built")
    scenario = standoff.load_scenario(str(REPO / "examples" / "terrain_ridge.toml"))
    trajectory = standoff.simulate(scenario)
    columns = trajectory.columns(scenario.sensor.limits)
    hidden = columns["occluded1"][1:] + columns["occluded2"][1:]
    assert hidden.sum() > 0
    assert np.all(columns["measured1"][columns["occluded1"] > 0.5] == 0)
    assert abs(columns["target_lat_deg"][0] - 35.7005) < 1e-9
    history = standoff.scenario_information(scenario, trajectory)
    assert np.isfinite(history.rho_max_m[-1])
