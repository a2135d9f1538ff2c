#pragma once
// A sweep study (scenarios/studies/*.yaml): one scenario, the methods, seeds, and axes whose
// values become `slammot run --set BLOCK.KEY=VALUE` overrides; the cross product is the job list.
//
//   scenario: intersection-occlusion
//   methods: all                 # or a list / comma list
//   frames: 200                  # optional: shorten each run
//   seeds: [1, 2]                # or {from: 1, to: 4}
//   curve_axis: gap_length       # the x axis of the ID-recovery / IDSW curves
//   axes:
//     - {name: gap_length, flag: --gap-length, values: {from: 0, to: 20}}
//     - {name: profile, set: detector.profile, values: [pvrcnn, pointrcnn]}
//   fixed: {detector.random_miss_rate: 0.0, --gap-period: 50}   # what every job gets
// An axis either sets a scenario key (`set: BLOCK.KEY`, BLOCK also tracker/odometry/joint, e.g.
// tracker.beta; those keys and values are checked on loading) or passes a run flag (`flag:` one
// of --gap-length, --gap-start, --gap-period).

#include <cstdint>
#include <string>
#include <vector>

namespace slammot::driver {

struct StudyAxis {
  std::string name;                 ///< Column name in the merged tables.
  std::string set_key;              ///< BLOCK.KEY the value is written to (see yaml_overrides)...
  std::string flag;                 ///< ... or the `slammot run` flag it is passed with.
  std::vector<std::string> values;  ///< YAML scalars, as text.
};

struct Study {
  std::string name;  ///< File stem.
  std::string scenario;
  std::string methods = "all";  ///< A `--method` selection.
  int frames = 0;               ///< 0: the scenario's full length.
  std::vector<std::uint64_t> seeds;
  std::vector<StudyAxis> axes;
  std::vector<std::string> fixed;  ///< "BLOCK.KEY=VALUE" overrides for every job.
  std::vector<std::string>
      fixed_flags;         ///< Run flags and values for every job ("--gap-period", "50").
  std::string curve_axis;  ///< Axis whose value is the forced gap length k (may be empty).
};

/// The run flags an axis or `fixed` may pass.
bool isStudyFlag(const std::string& flag);
/// Run switches a study may set in `fixed:` (value true or false): --gt-ego, --keep-dynamic-points.
bool isStudySwitch(const std::string& flag);

/// Parses a study file; every error names the file and the key. Unknown keys are errors.
Study loadStudy(const std::string& path);
/// Same, from text (`where` names the source in errors).
Study parseStudy(const std::string& yaml_text, const std::string& where);

}  // namespace slammot::driver
