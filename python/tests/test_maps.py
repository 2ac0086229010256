"""`standoff export` and `simulate --export` read back with GDAL/OGR (docs/maps.md).

The references are independent of the C++ side: positions are converted from trajectory.csv's
local x/y with pyproj (PROJ's geodetic <-> ECEF, and the east-north-up rotation written out
here), not GeographicLib; ellipse areas come from information.csv's covariance (pi sqrt(det P)
scale^2, times the inscribed 72-gon's n sin(2 pi/n)/(2 pi)); the file structures are read by
GDAL's own drivers (GeoJSON, LIBKML). Runs get their site by adding it to run.json, as the
[site] key of the scenario writes it there.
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

import standoff

ogr = pytest.importorskip("osgeo.ogr", reason="python3-gdal is not installed")
pyproj = pytest.importorskip("pyproj", reason="python3-pyproj is not installed")

REPO = pathlib.Path(__file__).resolve().parents[2]
VERTICES = 72
CHI2_95 = -2.0 * math.log(0.05)  # 5.991: the chi-square 2-dof 95 % point
#: The inscribed n-gon's share of the ellipse's area.
INSCRIBED = VERTICES * math.sin(2 * math.pi / VERTICES) / (2 * math.pi)

STATIC_SCENARIO = """
[time]
step_s = 1.0
steps = 130
[target]
position_m = [0, 0]
velocity_mps = [0, 0]
[[aircraft]]
start = { on_orbit = true, polar_angle_deg = 0 }
altitude_m = 300
[[aircraft]]
start = { on_orbit = true, polar_angle_deg = 90 }
altitude_m = 300
[policy]
name = "gvf"
standoff_m = 350
separation_deg = 90
[sensor]
bearing_sigma_deg = 1.0
range_sigma_m = 10
"""


def _cli() -> pathlib.Path:
    if "STANDOFF_CLI" in os.environ:
        return pathlib.Path(os.environ["STANDOFF_CLI"])
    return pathlib.Path(standoff.__file__).resolve().parents[2] / "standoff"


pytestmark = pytest.mark.skipif(not _cli().exists(), reason="the standoff CLI is not built")


def _run(*arguments, check=True):
    result = subprocess.run([str(_cli()), *map(str, arguments)], capture_output=True, text=True,
                            timeout=300)
    if check:
        assert result.returncode == 0, result.stderr
    return result


def _simulate(scenario: pathlib.Path, out: pathlib.Path, site: dict | None) -> pathlib.Path:
    _run("simulate", scenario, "--out", out)
    if site is not None:
        run = json.loads((out / "run.json").read_text())
        run["scenario"]["site"] = site
        (out / "run.json").write_text(json.dumps(run, indent=2))
    return out


def _table(path: pathlib.Path) -> dict:
    with path.open() as handle:
        rows = list(csv.DictReader(handle))
    return {name: np.array([float(row[name]) for row in rows]) for name in rows[0]}


class Enu:
    """The site's plane through PROJ: geodetic <-> ECEF, and the east-north-up rotation.

    standoff's convention ([site], docs/scenario-files.md): a point (x, y) of the plane at height
    h is the latitude and longitude whose ENU east and north at the site's height are (x, y),
    at height h (the height itself, not the ENU up). geodetic() finds them by Newton steps on
    PROJ's forward conversion (its own Jacobian by differences), independent of the C++ side's
    fixed point.
    """

    def __init__(self, site: dict):
        self.to_ecef = pyproj.Transformer.from_crs("EPSG:4979", "EPSG:4978", always_xy=True)
        self.to_geodetic = pyproj.Transformer.from_crs("EPSG:4978", "EPSG:4979", always_xy=True)
        self.site = site
        self.height = site.get("height_m", 0.0)
        lat, lon = math.radians(site["latitude_deg"]), math.radians(site["longitude_deg"])
        self.origin = np.array(self.to_ecef.transform(site["longitude_deg"], site["latitude_deg"],
                                                      self.height))
        self.rotation = np.array([  # rows: east, north, up in ECEF
            [-math.sin(lon), math.cos(lon), 0.0],
            [-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat)],
            [math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)]])

    def local(self, lon, lat, height=None):
        """East, north, up of geodetic positions (at the site's height when height is None)."""
        lon, lat = np.asarray(lon, float), np.asarray(lat, float)
        h = np.full(lon.shape, self.height) if height is None else np.asarray(height, float)
        ecef = np.vstack(self.to_ecef.transform(lon, lat, h)) - self.origin[:, None]
        return self.rotation @ ecef

    def geodetic(self, east, north, height):
        east, north = np.asarray(east, float), np.asarray(north, float)
        # Start from the ENU point on the tangent plane, then Newton on (lon, lat) -> (e, n).
        ecef = self.origin[:, None] + self.rotation.T @ np.vstack([east, north, 0 * east])
        lon, lat, _ = (np.asarray(v) for v in self.to_geodetic.transform(*ecef))
        step = 1e-6  # deg: a ~0.1 m difference, Jacobian good to ~1e-8 relative
        for _ in range(4):
            e0, n0, _ = self.local(lon, lat)
            e_lon, n_lon, _ = self.local(lon + step, lat)
            e_lat, n_lat, _ = self.local(lon, lat + step)
            a, b = (e_lon - e0) / step, (e_lat - e0) / step
            c, d = (n_lon - n0) / step, (n_lat - n0) / step
            miss_e, miss_n = east - e0, north - n0
            det = a * d - b * c
            lon = lon + (d * miss_e - b * miss_n) / det
            lat = lat + (a * miss_n - c * miss_e) / det
        return lon, lat, np.broadcast_to(np.asarray(height, float), lon.shape)


SITES = {
    "equator": {"latitude_deg": 0.0, "longitude_deg": -78.5, "height_m": 2800.0},
    "60N": {"latitude_deg": 60.0, "longitude_deg": 5.3, "height_m": 0.0},
    "alps": {"latitude_deg": 47.5, "longitude_deg": 8.25, "height_m": 420.0},
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("maps")
    static = base / "static.toml"
    static.write_text(STATIC_SCENARIO)
    made = {}
    for name, scenario, site in (("moving", REPO / "examples" / "camera_pair.toml", "alps"),
                                 ("static", static, "60N"),
                                 ("equator", REPO / "examples" / "radar_pair.toml", "equator")):
        folder = _simulate(scenario, base / name, SITES[site])
        for form in ("geojson", "kml", "czml"):
            _run("export", folder, "--format", form, "--out", folder / f"map.{form}")
        made[name] = (folder, SITES[site])
    return made


def _features(path: pathlib.Path, driver: str):
    source = ogr.GetDriverByName(driver).Open(str(path))
    assert source is not None, f"{driver} cannot open {path}"
    assert source.GetLayerCount() == 1
    layer = source.GetLayer(0)
    features = []
    for feature in layer:
        geometry = feature.GetGeometryRef()
        fields = {feature.GetFieldDefnRef(i).GetName(): feature.GetField(i)
                  for i in range(feature.GetFieldCount())}
        features.append((geometry.GetGeometryName(), geometry.Clone(), fields))
    return features


def _expected_counts(information: dict, moving: bool, every_s: float = 60.0):
    t = information["t_s"]
    epochs = len([m for m in np.arange(every_s, t[-1] + 1e-9, every_s)])
    epochs += 0 if math.isclose(t[-1] % every_s, 0.0, abs_tol=1e-9) else 1
    return epochs, (epochs if moving else 1)


@pytest.mark.parametrize("name", ["moving", "static", "equator"])
def test_geojson_reads_back_in_gdal_with_the_tracks_of_trajectory_csv(runs, name):
    folder, site = runs[name]
    trajectory = _table(folder / "trajectory.csv")
    information = _table(folder / "information.csv")
    scenario = json.loads((folder / "run.json").read_text())["scenario"]
    moving = name != "static"
    features = _features(folder / "map.geojson", "GeoJSON")
    epochs, circles = _expected_counts(information, moving)
    kinds = [fields["kind"] for _, _, fields in features]
    assert kinds == (["aircraft_track"] * 2 + ["target_path"] + ["standoff_circle"] * circles
                     + ["bound_ellipse"] * (2 * epochs) + ["run_summary"])
    types = [geometry_type for geometry_type, _, _ in features]
    assert types[:2] == ["LINESTRING"] * 2
    assert types[2] == ("LINESTRING" if moving else "POINT")
    assert set(types[3:-1]) == {"POLYGON"} and types[-1] == "POINT"

    enu = Enu(site)
    for i in (1, 2):
        geometry = features[i - 1][1]
        points = np.array(geometry.GetPoints())
        assert len(points) == len(trajectory["t_s"])
        altitude = scenario["aircraft"][i - 1]["altitude_m"]
        lon, lat, height = enu.geodetic(trajectory[f"x{i}_m"], trajectory[f"y{i}_m"],
                                        np.full(len(points), altitude))
        # 1e-9 deg is 0.1 mm of latitude: far above double round-off (1e-13 deg), far below any
        # convention slip (reading the height as ENU up moves a point 400 m from the site at
        # 600 m by 0.04 m, 4e-7 deg).
        assert np.max(np.abs(points[:, 0] - lon)) < 1e-9
        assert np.max(np.abs(points[:, 1] - lat)) < 1e-9
        assert np.max(np.abs(points[:, 2] - height)) < 1e-3
        if f"lat{i}_deg" in trajectory:  # trajectory.csv's own columns, with the [site] key
            assert np.max(np.abs(points[:, 0] - trajectory[f"lon{i}_deg"])) < 1e-9
            assert np.max(np.abs(points[:, 1] - trajectory[f"lat{i}_deg"])) < 1e-9
        assert features[i - 1][2]["t_s"] == pytest.approx(list(trajectory["t_s"]), abs=0)
    target = np.array(features[2][1].GetPoints())
    lon, lat, _ = enu.geodetic(trajectory["target_x_m"], trajectory["target_y_m"],
                               np.zeros(len(trajectory["t_s"])))
    if moving:
        assert np.max(np.abs(target[:, 0] - lon)) < 1e-9
        assert np.max(np.abs(target[:, 1] - lat)) < 1e-9
    else:
        assert abs(target[0, 0] - lon[0]) < 1e-9 and abs(target[0, 1] - lat[0]) < 1e-9


@pytest.mark.parametrize("name", ["moving", "static", "equator"])
def test_ellipse_areas_are_the_bounds(runs, name):
    folder, site = runs[name]
    information = _table(folder / "information.csv")
    trajectory = _table(folder / "trajectory.csv")
    enu = Enu(site)
    geod = pyproj.Geod(ellps="WGS84")
    by_time = {t: i for i, t in enumerate(information["t_s"])}
    features = _features(folder / "map.geojson", "GeoJSON")
    ellipses = [(g, f) for _, g, f in features if f["kind"] == "bound_ellipse"]
    assert ellipses
    for geometry, fields in ellipses:
        e = by_time[fields["epoch_t_s"]]
        det = information["p_xx_m2"][e] * information["p_yy_m2"][e] - information["p_xy_m2"][e] ** 2
        scale2 = 1.0 if fields["level"] == "1 sigma" else CHI2_95
        expected = math.pi * math.sqrt(det) * scale2 * INSCRIBED
        ring = np.array(geometry.GetGeometryRef(0).GetPoints())
        assert len(ring) == VERTICES + 1 and np.array_equal(ring[0], ring[-1])
        # Back on the plane through PROJ (at the site's height): the shoelace area. Tolerance
        # 1e-7 relative: the round trip through ECEF keeps ~1e-9 m on positions hundreds of
        # metres from the site, against axes of 0.3 m and more.
        east, north, _ = enu.local(ring[:, 0], ring[:, 1])
        area = 0.5 * np.sum(east[:-1] * north[1:] - east[1:] * north[:-1])
        assert area == pytest.approx(expected, rel=1e-7)  # positive: counter-clockwise
        # The centre is the target at that epoch.
        k = int(information["k"][e])
        assert np.mean(east[:-1]) == pytest.approx(trajectory["target_x_m"][k], abs=1e-6)
        assert np.mean(north[:-1]) == pytest.approx(trajectory["target_y_m"][k], abs=1e-6)
        # On the ellipsoid (pyproj.Geod): the plane lies at the site's height above it, so the
        # footprint there is smaller by about 2 h / R (8.8e-4 at 2800 m) and the tangent plane's
        # own distortion is (d/R)^2 ~ 1e-8 at a few hundred metres; 1e-3 covers both.
        geod_area, _ = geod.polygon_area_perimeter(ring[:, 0], ring[:, 1])
        assert geod_area == pytest.approx(expected, rel=1e-3)
        assert geod_area > 0  # pyproj: positive for counter-clockwise rings
        assert fields["area_m2"] == pytest.approx(math.pi * math.sqrt(det) * scale2, rel=1e-12)
        assert fields["eta_hat"] == pytest.approx(information["eta_hat"][e], rel=1e-15)
        assert fields["rho_max_m"] == pytest.approx(information["rho_max_m"][e], rel=1e-15)
        assert fields["cep95_m"] > 0
    run = json.loads((folder / "run.json").read_text())
    summary = [f for _, _, f in features if f["kind"] == "run_summary"][0]
    assert summary["final_eta_hat"] == pytest.approx(run["summary"]["final_eta_hat"], rel=1e-15)
    assert summary["final_cep95_m"] == pytest.approx(run["summary"]["final_cep95_m"], rel=1e-15)
    # The last ellipse is the final bound: its CEP95 is run.json's.
    assert ellipses[-1][1]["cep95_m"] == pytest.approx(run["summary"]["final_cep95_m"], rel=1e-9)


def test_standoff_circle_has_the_minimum_standoff_radius(runs):
    folder, site = runs["static"]
    features = _features(folder / "map.geojson", "GeoJSON")
    circle = [g for _, g, f in features if f["kind"] == "standoff_circle"]
    assert len(circle) == 1
    ring = np.array(circle[0].GetGeometryRef(0).GetPoints())
    east, north, _ = Enu(site).local(ring[:, 0], ring[:, 1])
    assert np.hypot(east, north) == pytest.approx(np.full(len(east), 350.0), abs=1e-6)


@pytest.mark.parametrize("name", ["moving", "static"])
def test_kml_reads_back_in_gdal_libkml_with_tracks_times_and_numbers(runs, name):
    folder, site = runs[name]
    trajectory = _table(folder / "trajectory.csv")
    information = _table(folder / "information.csv")
    scenario = json.loads((folder / "run.json").read_text())["scenario"]
    geojson = _features(folder / "map.geojson", "GeoJSON")
    kml = _features(folder / "map.kml", "LIBKML")
    assert len(kml) == len(geojson)
    assert [t for t, _, _ in kml] == [t for t, _, _ in geojson]  # gx:Track reads as LINESTRING
    enu = Enu(site)
    for i in (1, 2):
        points = np.array(kml[i - 1][1].GetPoints())
        lon, lat, _ = enu.geodetic(trajectory[f"x{i}_m"], trajectory[f"y{i}_m"],
                                   np.full(len(points), scenario["aircraft"][i - 1]["altitude_m"]))
        assert np.max(np.abs(points[:, 0] - lon)) < 1e-9
        assert np.max(np.abs(points[:, 1] - lat)) < 1e-9
        assert kml[i - 1][2]["Name"] == f"aircraft {i}"
    ellipses = [f for _, _, f in kml if f.get("kind") == "bound_ellipse"]
    epochs, _ = _expected_counts(information, name != "static")
    assert len(ellipses) == 2 * epochs
    last = ellipses[-1]
    assert float(last["rho_max_m"]) == pytest.approx(information["rho_max_m"][-1], rel=1e-15)
    assert float(last["eta_hat"]) == pytest.approx(information["eta_hat"][-1], rel=1e-15)
    assert last["begin"] is not None  # the ellipse's TimeSpan, for the time slider
    summary = [f for _, _, f in kml if f.get("kind") == "run_summary"][0]
    run = json.loads((folder / "run.json").read_text())
    assert float(summary["final_rho_max_m"]) == pytest.approx(run["summary"]["final_rho_max_m"],
                                                              rel=1e-15)
    text = (folder / "map.kml").read_text()
    assert text.count("<when>") == 2 * len(trajectory["t_s"]) + (
        len(trajectory["t_s"]) if name != "static" else 0)


def test_czml_has_the_required_fields_and_time_tagged_positions(runs):
    folder, site = runs["moving"]
    trajectory = _table(folder / "trajectory.csv")
    packets = json.loads((folder / "map.czml").read_text())
    assert isinstance(packets, list)
    document = packets[0]
    # The CZML structure: the first packet is the document, id "document", version "1.0".
    assert document["id"] == "document" and document["version"] == "1.0"
    start, stop = document["clock"]["interval"].split("/")
    assert start == "2000-01-01T00:00:00Z" and stop == "2000-01-01T00:05:00Z"  # 300 s
    ids = [packet["id"] for packet in packets]
    assert len(ids) == len(set(ids)), "packet ids must be unique"
    enu = Enu(site)
    scenario = json.loads((folder / "run.json").read_text())["scenario"]
    for i in (1, 2):
        packet = packets[ids.index(f"aircraft{i}")]
        values = np.array(packet["position"]["cartographicDegrees"]).reshape(-1, 4)
        assert packet["position"]["epoch"] == start
        assert np.array_equal(values[:, 0], trajectory["t_s"])
        lon, lat, _ = enu.geodetic(trajectory[f"x{i}_m"], trajectory[f"y{i}_m"],
                                   np.full(len(values), scenario["aircraft"][i - 1]["altitude_m"]))
        assert np.max(np.abs(values[:, 1] - lon)) < 1e-9
        assert np.max(np.abs(values[:, 2] - lat)) < 1e-9
    polygons = [p for p in packets if "polygon" in p]
    assert polygons and all("availability" in p for p in polygons)
    for packet in polygons:
        begin, end = packet["availability"].split("/")
        assert start <= begin <= end <= stop
        assert len(packet["polygon"]["positions"]["cartographicDegrees"]) == 3 * VERTICES


def test_export_options_and_errors(tmp_path, runs):
    folder, _ = runs["moving"]
    out = tmp_path / "every30.geojson"
    _run("export", folder, "--format", "geojson", "--out", out, "--ellipse-every-s", 30,
         "--start-utc", "2024-06-01T09:30:00Z")
    features = json.loads(out.read_text())["features"]
    ellipses = [f for f in features if f["properties"]["kind"] == "bound_ellipse"]
    assert [f["properties"]["epoch_t_s"] for f in ellipses[::2]] == [30.0 * m for m in range(1, 11)]
    assert ellipses[0]["properties"]["time_utc"] == "2024-06-01T09:30:30Z"

    # No site: one line naming what to add, exit 2, no file.
    plain = _simulate(REPO / "examples" / "camera_pair.toml", tmp_path / "plain", None)
    result = _run("export", plain, "--format", "kml", "--out", tmp_path / "x.kml", check=False)
    assert result.returncode == 2
    assert "the run has no [site]: add [site] latitude_deg, longitude_deg" in result.stderr
    assert not (tmp_path / "x.kml").exists()
    result = _run("simulate", REPO / "examples" / "camera_pair.toml", "--out", tmp_path / "s",
                  "--export", "geojson", check=False)
    assert result.returncode == 2 and "the run has no [site]" in result.stderr
    assert not (tmp_path / "s" / "run.json").exists()
    result = _run("export", folder, "--format", "shapefile", "--out", tmp_path / "x", check=False)
    assert result.returncode == 2 and "--format = shapefile" in result.stderr
    result = _run("export", folder, "--format", "czml", "--out", tmp_path / "y.czml",
                  "--start-utc", "tomorrow", check=False)
    assert result.returncode == 2 and "start_utc" in result.stderr
    result = _run("export", tmp_path / "nowhere", "--format", "czml", "--out", tmp_path / "z",
                  check=False)
    assert result.returncode == 2 and "run.json" in result.stderr


def test_python_export_writes_what_the_cli_writes(tmp_path, runs):
    folder, _ = runs["moving"]
    if not standoff.HAVE_CORE:
        pytest.skip("standoff._core is not built")
    text = standoff.export(folder, "geojson")
    assert text == (folder / "map.geojson").read_text()
    written = standoff.export(folder, "kml", out=tmp_path / "py.kml")
    assert written == (tmp_path / "py.kml").read_text() == (folder / "map.kml").read_text()
    with pytest.raises(ValueError, match="format = gpx"):
        standoff.export(folder, "gpx")


def test_simulate_export_with_a_site_in_the_scenario(tmp_path):
    """simulate --export on a scenario with [site]: the same files as `standoff export`."""
    scenario = tmp_path / "site.toml"
    scenario.write_text(STATIC_SCENARIO + "[site]\nlatitude_deg = 60.0\nlongitude_deg = 5.3\n")
    out = tmp_path / "run"
    result = _run("simulate", scenario, "--out", out, "--export", "geojson", "--export", "kml",
                  check=False)
    if result.returncode == 2 and "site" in result.stderr and "run has no" not in result.stderr:
        pytest.skip("this build's scenario reader has no [site] yet (issue 21, geodetic part)")
    assert result.returncode == 0, result.stderr
    run = json.loads((out / "run.json").read_text())
    assert {"run.geojson", "run.kml"} <= set(run["files"])
    for form in ("geojson", "kml"):
        _run("export", out, "--format", form, "--out", tmp_path / f"again.{form}")
        assert (tmp_path / f"again.{form}").read_text() == (out / f"run.{form}").read_text()


def test_recommend_with_a_site_writes_the_recommended_plan_as_geojson(tmp_path):
    scenario = tmp_path / "survey.toml"
    scenario.write_text((REPO / "examples" / "recommend_survey_pair.toml").read_text()
                        + "\n[site]\nlatitude_deg = 0.5\nlongitude_deg = 36.8\nheight_m = 1600\n")
    out = tmp_path / "rec"
    result = _run("recommend", scenario, "--out", out, "--horizon-s", 60, "--policies", "gvf",
                  "--separations-deg", 90, "--standoff-factors", 1.1, "--no-plot", check=False)
    if result.returncode == 2 and "site" in result.stderr:
        pytest.skip("this build's scenario reader has no [site] yet (issue 21, geodetic part)")
    assert result.returncode == 0, result.stderr
    features = _features(out / "recommended.geojson", "GeoJSON")
    assert [f["kind"] for _, _, f in features][:3] == ["aircraft_track", "aircraft_track",
                                                      "target_path"]
    record = json.loads((out / "recommendation.json").read_text())
    assert "recommended.geojson" in record["files"]
    # The same file as simulating recommended.toml and exporting it.
    run = _simulate(out / "recommended.toml", tmp_path / "flown", None)
    _run("export", run, "--format", "geojson", "--out", tmp_path / "flown.geojson")
    flown = json.loads((tmp_path / "flown.geojson").read_text())
    mine = json.loads((out / "recommended.geojson").read_text())
    assert [f["geometry"] for f in flown["features"]] == [f["geometry"] for f in mine["features"]]


def test_recommend_over_terrain_writes_a_recommended_toml_that_reads_back_anywhere(tmp_path):
    """The user's elevation_file is relative to their scenario's folder: recommended.toml (in
    another folder) carries the absolute path, so it flies from any working folder."""
    out = tmp_path / "rec"
    # 60 s of the example: each aircraft loses the target behind the ridge for half of it, and
    # the default visibility floor (0.95) says so, naming the terrain.
    refused = _run("recommend", REPO / "examples" / "terrain_ridge.toml", "--out",
                   tmp_path / "strict", "--horizon-s", 60, "--policies", "gvf",
                   "--separations-deg", 90, "--standoff-factors", 1.1, "--no-plot", check=False)
    assert "No candidate sees the target" in refused.stdout + refused.stderr
    assert "the terrain between the orbits and the target" in refused.stdout + refused.stderr
    _run("recommend", REPO / "examples" / "terrain_ridge.toml", "--out", out, "--horizon-s", 60,
         "--policies", "gvf", "--separations-deg", 90, "--standoff-factors", 1.1, "--no-plot",
         "--min-measured-fraction", 0)
    text = (out / "recommended.toml").read_text()
    line = next(l for l in text.splitlines() if l.strip().startswith("elevation_file"))
    path = pathlib.Path(line.split("=", 1)[1].strip().strip("\""))
    assert path.is_absolute() and path == (REPO / "examples" / "terrain_ridge_dem.tif").resolve()
    result = subprocess.run([str(_cli()), "simulate", str(out / "recommended.toml"), "--out",
                             str(tmp_path / "flown")], capture_output=True, text=True,
                            cwd=tmp_path, timeout=300)
    assert result.returncode == 0, result.stderr
    assert (out / "recommended.geojson").exists()


def test_recommend_without_a_site_writes_no_map(tmp_path):
    out = tmp_path / "rec"
    _run("recommend", REPO / "examples" / "recommend_survey_pair.toml", "--out", out,
         "--horizon-s", 60, "--policies", "gvf", "--separations-deg", 90,
         "--standoff-factors", 1.1, "--no-plot")
    assert (out / "recommended.toml").exists()
    assert not (out / "recommended.geojson").exists()


@pytest.mark.skipif(not (REPO / "examples" / "terrain_ridge.toml").exists(),
                    reason="the terrain example of issue 21's geodetic part is not here yet")
def test_simulate_export_of_the_terrain_example_matches_trajectory_csv(tmp_path):
    """With [site] and [terrain], trajectory.csv has lat/lon and per-row heights: the map's
    positions are those (1e-9 deg, 1 mm), the heights follow the terrain."""
    out = tmp_path / "ridge"
    _run("simulate", REPO / "examples" / "terrain_ridge.toml", "--out", out, "--export",
         "geojson", "--export", "kml")
    trajectory = _table(out / "trajectory.csv")
    for path, driver in ((out / "run.geojson", "GeoJSON"), (out / "run.kml", "LIBKML")):
        features = _features(path, driver)
        for i in (1, 2):
            points = np.array(features[i - 1][1].GetPoints())
            assert np.max(np.abs(points[:, 0] - trajectory[f"lon{i}_deg"])) < 1e-9
            assert np.max(np.abs(points[:, 1] - trajectory[f"lat{i}_deg"])) < 1e-9
            if f"height{i}_m" in trajectory and driver == "GeoJSON":
                assert np.max(np.abs(points[:, 2] - trajectory[f"height{i}_m"])) < 1e-3
