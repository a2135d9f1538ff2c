// libFuzzer entry point (built only with -DSLAMMOT_FUZZ=ON and clang; see tests/fuzz/README.md).

#include <cstddef>
#include <cstdint>

#include "kitti_fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  slammot::test::fuzzKittiParsers(data, size);
  return 0;
}
