// Shared body of the mesh-file fuzzers: the input bytes become a file with the format's
// extension (the loaders read files), then load_mesh must either return a mesh or throw
// std::invalid_argument (MeshError). Anything else -- a crash, a sanitizer report, another
// exception type, a hang -- is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "matgrasp/geometry/mesh.hpp"

inline int fuzz_mesh_file(const std::uint8_t* data, size_t size, const char* extension) {
  static const std::string path = "/tmp/matgrasp-fuzz-" + std::to_string(getpid()) + "." + extension;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    matgrasp::MeshOptions options;
    options.allow_open = true;  // reach the repair code with open meshes too
    const matgrasp::TriangleMesh m = matgrasp::load_mesh(path, options);
    (void)matgrasp::validate_mesh(m);
  } catch (const std::invalid_argument&) {
    // The documented outcome for bad input.
  }
  return 0;
}
