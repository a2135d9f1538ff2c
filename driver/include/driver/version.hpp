#pragma once

namespace slammot::driver {

/// `schema_version` of every JSON file the tool writes (results.json of run and kitti,
/// run_config.json, eval.json, study.json, job.json; schemas in docs/schemas/). Keys are only
/// added (docs/results-json.md); a rename or removal would bump it.
constexpr int kJsonSchemaVersion = 1;

/// Project version, as CMake's project() states it.
const char* version();

}  // namespace slammot::driver
