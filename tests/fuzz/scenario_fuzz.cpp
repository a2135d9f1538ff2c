// libFuzzer entry point of the scenario YAML loader (tests/fuzz/README.md).

#include <cstddef>
#include <cstdint>

#include "scenario_fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  slammot::test::fuzzScenarioYaml(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
