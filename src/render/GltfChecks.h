// The checks a glTF file passes before VTK's loader reads it (internal to the render library):
// the GLB container, every buffer's real size, every index and byte range.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <vtkGLTFDocumentLoader.h>

namespace sharksim::render::gltf {

using Model = vtkGLTFDocumentLoader::Model;

[[noreturn]] void fail(const std::string& path, const std::string& what);

struct Container {
  bool binary = false;
  std::uint64_t bin_bytes = 0;  // the BIN chunk's length: buffer 0 of a .glb
};

// The GLB header and chunk table; a text file is not binary. Throws naming the path.
Container checkContainer(const std::string& path);
// Declared length of every buffer, after checking the data behind it is at least that long.
std::vector<std::uint64_t> bufferBytes(const std::string& path, const Model& model,
                                       const Container& c);
// Every index the loader follows and every byte range it copies, against the model.
void checkRanges(const std::string& path, const Model& m, const std::vector<std::uint64_t>& bytes);

}  // namespace sharksim::render::gltf
