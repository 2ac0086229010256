// `standoff export RUN_DIR --format geojson|kml|czml --out FILE`: a simulate folder as a file
// that map tools open (docs/maps.md).
#include <fmt/format.h>

#include "commands.hpp"
#include "standoff/error.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/information/circular_error.hpp"
#include "standoff/io/map_export.hpp"
#include "standoff/io/run_tables.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/io/table.hpp"
#include "standoff/simulation.hpp"

namespace standoff::cli {
namespace {

struct ExportArguments {
  std::string run_dir;
  std::string format;
  std::string out;
  double ellipse_every_s = 60.0;
  std::string start_utc = MapExportOptions{}.start_utc;
};

}  // namespace

std::string export_run_map(const std::filesystem::path& run_dir, MapFormat format,
                           const std::filesystem::path& out, const MapExportOptions& options) {
  const std::string text = map_text(map_run_from_folder(run_dir, options), format);
  write_file_atomically(out, text);
  return out.string();
}

std::string simulated_map(const Scenario& scenario, const std::string& scenario_file,
                          MapFormat format) {
  // As `standoff simulate` flies it: a policy that plans on an estimate flies its realisation
  // of seed 1 with the default estimator (run 0 of montecarlo --seed 1).
  EstimatorSettings estimator;
  estimator.name = parse_estimator("ekf", "--estimator");
  estimator.init = parse_initialisation("measurements", "--init");
  const Trajectory trajectory = plans_on_estimate(scenario)
                                    ? simulate_estimated(scenario, 1, estimator)
                                    : simulate(scenario);
  const InformationHistory history = scenario_information(scenario, trajectory);
  nlohmann::json run;
  run["scenario_file"] = scenario_file;
  run["scenario"] = scenario_to_json(scenario);
  run["sigma_hat"] = finite_or_text(scenario.sensor.sigma_hat(scenario.policy.standoff_m));
  run["summary"] = run_summary(trajectory, history);
  run["summary"]["minimum_standoff_m"] = scenario.policy.minimum_range_m();
  if (history.epochs() > 0) {
    const int last = history.epochs() - 1;
    Eigen::Matrix2d covariance;
    covariance << history.position_covariance_m2(last, 0), history.position_covariance_m2(last, 1),
        history.position_covariance_m2(last, 1), history.position_covariance_m2(last, 2);
    run["summary"]["final_cep_m"] = finite_or_text(circular_error_probable_m(covariance));
    run["summary"]["final_cep95_m"] = finite_or_text(circular_error_radius_m(covariance, 0.95));
  }
  const MapRun map = map_run_from_tables(
      run, trajectory_table(trajectory, scenario.sensor.limits),
      information_table(history, scenario.time.step_s, scenario.aircraft.front().nominal_speed_mps,
                        scenario.policy.standoff_m));
  return map_text(map, format);
}

Runner add_export_command(CLI::App& app) {
  auto arguments = std::make_shared<ExportArguments>();
  app.footer(
      "Write a folder of `standoff simulate` (run.json, trajectory.csv, information.csv) as a\n"
      "file that map tools open. The run needs a site: its scenario's [site] latitude_deg,\n"
      "longitude_deg (height_m) places the plane (x east, y north, metres) on the WGS-84\n"
      "ellipsoid; every point is converted as [site] defines it (east and north at the site's\n"
      "height, GeographicLib's exact local tangent plane; docs/maps.md).\n"
      "What the file holds, in this order:\n"
      "  aircraft tracks      one line per aircraft, with its times (t_s; KML <when>, CZML\n"
      "                       time-tagged positions) at its altitude\n"
      "  target               its path (a point when it does not move)\n"
      "  minimum standoff     the circle of the minimum standoff about the target: once for a\n"
      "                       static target, at each ellipse epoch for a moving one\n"
      "  bound ellipses       the position CRLB's 1 sigma and 95 % ellipses (1 sigma scaled by\n"
      "                       sqrt(5.991), the chi-square 2-dof 95 % point) about the target,\n"
      "                       every --ellipse-every-s seconds and at the last epoch, with\n"
      "                       eta_hat, rho_max_m, cep95_m, the axes and the area\n"
      "  the run's numbers    a point at the target's last position: the summary of run.json\n"
      "                       (final eta_hat, rho_max, CEP, CEP95, ...)\n"
      "Formats:\n"
      "  geojson  RFC 7946 FeatureCollection: [lon, lat, height] positions, counter-clockwise\n"
      "           rings; opens in QGIS, geojson.io, GDAL/OGR (ogrinfo FILE)\n"
      "  kml      KML 2.2 for Google Earth: tracks as gx:Track (the time slider plays them),\n"
      "           ellipses shown over their epoch's time span, numbers in ExtendedData\n"
      "  czml     for Cesium: a document packet with the run's clock, time-tagged positions\n"
      "Heights are the run's (altitude_m; with [terrain] trajectory.csv's height columns), in\n"
      "the site's vertical reference (no geoid model: give heights above mean sea level for\n"
      "KML, whose 'absolute' is above sea level; Cesium's heights are ellipsoidal). The\n"
      "scenario has no date: the times start at --start-utc.\n"
      "Examples:\n"
      "  standoff simulate my_site.toml --out out/run\n"
      "  standoff export out/run --format kml --out out/run.kml\n"
      "  standoff export out/run --format geojson --out out/run.geojson --ellipse-every-s 30\n"
      "  standoff simulate my_site.toml --out out/run --export czml   (writes out/run/run.czml)\n"
      "Exit status: 0 done, 2 bad arguments or a run without a [site], 3 not built yet (a run\n"
      "across the antimeridian), 4 the file could not be written.");
  app.add_option("run_dir", arguments->run_dir, "folder written by standoff simulate")
      ->required()
      ->type_name("RUN_DIR");
  app.add_option("--format", arguments->format, "geojson, kml or czml")
      ->required()
      ->type_name("FORMAT");
  app.add_option("--out", arguments->out, "the file to write (replaced atomically)")
      ->required()
      ->type_name("FILE");
  app.add_option("--ellipse-every-s", arguments->ellipse_every_s,
                 "seconds of run time between drawn ellipses (default 60; 0: the last epoch only)")
      ->type_name("S");
  app.add_option("--start-utc", arguments->start_utc,
                 "UTC time of t = 0 for KML's and CZML's times (default 2000-01-01T00:00:00Z)")
      ->type_name("TIME");
  return [arguments]() {
    const MapFormat format = parse_map_format(arguments->format, "--format");
    MapExportOptions options;
    options.ellipse_every_s = arguments->ellipse_every_s;
    options.start_utc = arguments->start_utc;
    const std::filesystem::path out(arguments->out);
    if (out.empty() || std::filesystem::is_directory(out)) {
      throw InputError("--out", arguments->out, "must be a file name, not a folder");
    }
    const std::string written =
        export_run_map(arguments->run_dir, format, out, options);
    print_progress(fmt::format("export: wrote {}", written));
    return 0;
  };
}

}  // namespace standoff::cli
