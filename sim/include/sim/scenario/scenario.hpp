#pragma once
// A scenario (scenarios/<name>/scenario.yaml): SUMO network and routes, the ego, duration, seed,
// sensor and static scene extras. The file's other blocks (detector, evaluation, expected,
// methods, tracker, odometry, joint) are the driver's to parse: scenario_file.hpp hands them over.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/lidar/lidar_config.hpp"
#include "sim/lidar/static_world.hpp"
#include "slammot/core/box3.hpp"
#include "slammot/core/object_class.hpp"

namespace slammot::sim {

/// Bad scenario input; the message names the file and the key.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SumoSettings {
  std::filesystem::path net_file;                       ///< key sumo.net (relative to the YAML).
  std::filesystem::path routes_file;                    ///< key sumo.routes.
  std::vector<std::filesystem::path> additional_files;  ///< key sumo.additional (optional).
  double lanechange_duration_s = 3.0;  ///< > 0: lane changes take this long (no 3.2 m jumps).
  double lateral_resolution_m = 0.0;   ///< > 0: sublane model instead of lanechange.duration.
  double context_margin_m = 10.0;      ///< Subscription radius = sensor max range + this.
};

/// A vehicle standing in the scene for the whole run (not in SUMO); a ground-truth object.
struct ParkedVehicle {
  std::string name;
  ObjectClass cls = ObjectClass::kCar;
  Box3 box_world;
};

/// Buildings filling the blocks between the network's edges (key scene.buildings.from_blocks).
struct BlockBuildings {
  bool enabled = false;
  double setback_m = 4.0;     ///< Free margin beyond the outermost lane edge.
  double min_height_m = 8.0;  ///< Heights drawn per block in [min, max] from the seed.
  double max_height_m = 20.0;
  double cell_m = 1.0;        ///< Raster resolution of the block finder.
  double min_area_m2 = 30.0;  ///< Smaller blocks are left empty.
  /// Blocks split into lots of about this frontage, each its own height and set back by a random
  /// inset, so facades have steps and gaps as real streets do (0 = one building per block).
  double lot_length_m = 0.0;
  double lot_max_inset_m = 2.0;  ///< Each lot shrinks by a random 0.3 .. this on every side.
};

struct StreetFurniture {  ///< key scene.street_furniture
  bool enabled = false;
  double pole_spacing_m = 20.0;   ///< Along each road side.
  double spacing_jitter_m = 4.0;  ///< Uniform +- along the road (from the seed).
  double curb_offset_m = 1.5;     ///< Beyond the outermost lane edge.
  double pole_width_m = 0.3;
  double pole_height_m = 5.0;
};

struct Scenario {
  std::string name;
  std::filesystem::path file;  ///< The scenario.yaml it came from.
  std::string description;
  SumoSettings sumo;
  std::string ego_id;
  double duration_s = 30.0;
  std::uint64_t seed = 1;
  LidarConfig sensor;
  StaticWorld world;  ///< Ground (from the net boundary), buildings, obstacles.
  BlockBuildings block_buildings;
  StreetFurniture street_furniture;
  std::vector<ParkedVehicle> parked;
};

/// $SLAMMOT_SCENARIOS_DIR, or <repo>/scenarios.
std::filesystem::path scenariosDir();
/// Resolves a bare name to <scenariosDir()>/<name>/scenario.yaml; a path (with '/' or ending in
/// .yaml) is taken as is.
std::filesystem::path resolveScenarioPath(const std::filesystem::path& name_or_path);
/// Loads and checks a scenario (files exist, keys known, route edges in the net). Throws
/// ScenarioError naming the file and key.
Scenario loadScenario(const std::filesystem::path& name_or_path);
/// "<file>:<line>:<column>" of a dotted key (`tracker.beta`, `detector.noise.sigma_m`) in a YAML
/// file, or "" when the file does not hold it: the parsers of the blocks the driver reads name
/// keys, not places, so errors about them look the key up here.
std::string yamlKeyLocation(const std::filesystem::path& file, const std::string& dotted_key);
/// Throws ScenarioError "<where>:<line>:<col>: <path>: duplicate key '<k>' (first on line <n>)"
/// when a mapping of the YAML text holds a key twice (yaml-cpp keeps the first silently). Text
/// that does not parse is left to the caller's parser.
void rejectDuplicateYamlKeys(const std::string& yaml_text, const std::string& where);

}  // namespace slammot::sim
