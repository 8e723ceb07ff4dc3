// libFuzzer target: off files through matgrasp::load_mesh (scripts/fuzz off).
#include "fuzz_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  return fuzz_mesh_file(data, size, "off");
}
