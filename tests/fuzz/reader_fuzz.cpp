// libFuzzer entry point of one KITTI reader, chosen at compile time by SLAMMOT_FUZZ_READER (a
// FuzzReader enumerator); built only with -DSLAMMOT_FUZZ=ON and clang (tests/fuzz/README.md).

#include <cstddef>
#include <cstdint>

#include "reader_fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using slammot::test::FuzzReader;
  slammot::test::fuzzKittiReader(FuzzReader::SLAMMOT_FUZZ_READER,
                                 std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
