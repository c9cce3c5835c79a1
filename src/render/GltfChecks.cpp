// VTK 9.1's vtkGLTFDocumentLoader trusts the file: it copies accessors out of buffers without
// bounds checks. These checks run before it reads any data.
#include "render/GltfChecks.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace sharksim::render::gltf {
namespace {

namespace fs = std::filesystem;
using std::to_string;
constexpr std::uint32_t kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "GLB headers are read as they lie");

}  // namespace

void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what);
}

namespace {

std::uint32_t u32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

std::int64_t componentBytes(vtkGLTFDocumentLoader::ComponentType t) {
  using T = vtkGLTFDocumentLoader::ComponentType;
  return t == T::BYTE || t == T::UNSIGNED_BYTE ? 1
                                               : (t == T::SHORT || t == T::UNSIGNED_SHORT ? 2 : 4);
}

}  // namespace

// The GLB header and chunk table (glTF 2.0, 4.4): a truncated file is caught here, before VTK
// reads chunk lengths that run past the end.
Container checkContainer(const std::string& path) {
  std::error_code ec;
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read the file (" + ec.message() + ")");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open the file");
  char head[20] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  Container c;
  if (got >= 4 && std::memcmp(head, "glTF", 4) == 0) {
    c.binary = true;
    if (got < 20) fail(path, "truncated binary glTF: " + to_string(size) + " bytes");
    if (u32(head + 4) != 2) fail(path, "binary glTF version " + to_string(u32(head + 4)));
    if (u32(head + 8) != size) {
      fail(path, "truncated or damaged binary glTF: the header says " + to_string(u32(head + 8)) +
                     " bytes, the file has " + to_string(size));
    }
    const std::uint64_t bin_at = 20 + std::uint64_t{u32(head + 12)};
    if (u32(head + 16) != kChunkJson || bin_at > size)
      fail(path, "damaged binary glTF: no JSON chunk where the header puts it");
    char bin[8];
    if (bin_at + 8 <= size && in.seekg(static_cast<std::streamoff>(bin_at)) && in.read(bin, 8) &&
        u32(bin + 4) == kChunkBin) {
      if (bin_at + 8 + u32(bin) > size) fail(path, "truncated binary glTF: the BIN chunk is cut");
      c.bin_bytes = u32(bin);
    }
    return c;
  }
  // VTK 9.1 treats *.glb as binary and anything else as JSON text.
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".glb") fail(path, "not a binary glTF file (it does not start with 'glTF')");
  for (std::size_t i = 0; i < got; ++i) {
    if (std::isspace(static_cast<unsigned char>(head[i]))) continue;
    if (head[i] != '{') fail(path, "not a glTF file (neither binary glTF nor JSON)");
    break;
  }
  return c;
}

// Declared length of every buffer, after checking the data behind it is at least that long.
std::vector<std::uint64_t> bufferBytes(const std::string& path, const Model& model,
                                       const Container& c) {
  nlohmann::json buffers;
  try {
    buffers = nlohmann::json::parse(model.BufferMetaData.empty() ? "[]" : model.BufferMetaData);
  } catch (const std::exception&) {
    fail(path, "unreadable buffer list");
  }
  std::vector<std::uint64_t> out;
  for (std::size_t b = 0; b < buffers.size(); ++b) {
    const nlohmann::json& buffer = buffers[b];
    const auto length = buffer.find("byteLength");
    if (length == buffer.end() || !length->is_number_unsigned())
      fail(path, "buffer " + to_string(b) + " has no byteLength");
    const std::uint64_t declared = length->get<std::uint64_t>();
    std::uint64_t actual = b == 0 && c.binary ? c.bin_bytes : 0;
    const auto uri_it = buffer.find("uri");
    if (uri_it != buffer.end() && uri_it->is_string()) {
      const std::string uri = uri_it->get<std::string>();
      if (uri.rfind("data:", 0) == 0) {
        const std::size_t comma = uri.find(',');  // base64: 3 bytes per 4 characters
        actual = comma == std::string::npos ? 0 : (uri.size() - comma - 1) / 4 * 3;
      } else {
        std::error_code ec;
        actual = fs::file_size(fs::path(path).parent_path() / uri, ec);
        if (ec) fail(path, "cannot read buffer file '" + uri + "' (" + ec.message() + ")");
      }
    }
    if (actual < declared) {
      fail(path, "truncated: buffer " + to_string(b) + " should hold " + to_string(declared) +
                     " bytes but has " + to_string(actual));
    }
    out.push_back(declared);
  }
  return out;
}

// Every index the loader follows and every byte range it copies, checked against the model.
void checkRanges(const std::string& path, const Model& m, const std::vector<std::uint64_t>& bytes) {
  const auto bad = [&](const std::string& what) { fail(path, "damaged glTF: " + what); };
  const auto n_accessors = static_cast<int>(m.Accessors.size());
  const auto accessorOk = [&](int a) { return a >= 0 && a < n_accessors; };
  for (std::size_t v = 0; v < m.BufferViews.size(); ++v) {
    const auto& view = m.BufferViews[v];
    if (view.Buffer < 0 || static_cast<std::size_t>(view.Buffer) >= bytes.size() ||
        view.ByteOffset < 0 || view.ByteLength < 0 || view.ByteStride < 0 ||
        std::uint64_t(view.ByteOffset) + std::uint64_t(view.ByteLength) > bytes[view.Buffer])
      bad("buffer view " + to_string(v) + " lies outside its buffer");
  }
  for (int a = 0; a < n_accessors; ++a) {
    const auto& acc = m.Accessors[a];
    if (acc.IsSparse) bad("sparse accessors are not supported (accessor " + to_string(a) + ")");
    if (acc.BufferView < 0) continue;  // VTK refuses it without reading anything
    if (acc.BufferView >= static_cast<int>(m.BufferViews.size()))
      bad("accessor " + to_string(a) + " has no buffer view");
    const auto& view = m.BufferViews[acc.BufferView];
    const std::int64_t element = componentBytes(acc.ComponentTypeValue) * acc.NumberOfComponents;
    const std::int64_t step = view.ByteStride > 0 ? view.ByteStride : element;
    if (acc.Count < 1 || acc.ByteOffset < 0 ||
        acc.ByteOffset + step * (acc.Count - 1) + element > view.ByteLength)
      bad("accessor " + to_string(a) + " reads past its buffer view");
  }
  for (const auto& mesh : m.Meshes) {
    for (const auto& prim : mesh.Primitives) {
      for (const auto& [name, a] : prim.AttributeIndices)
        if (!accessorOk(a)) bad("attribute " + name + " has no accessor");
      for (const auto& target : prim.Targets)
        for (const auto& [name, a] : target.AttributeIndices)
          if (!accessorOk(a)) bad("morph target " + name + " has no accessor");
      if (prim.IndicesId >= 0 &&
          (!accessorOk(prim.IndicesId) || m.Accessors[prim.IndicesId].BufferView < 0))
        bad("a primitive's indices have no accessor");
    }
  }
  for (const auto& skin : m.Skins) {
    if (skin.InverseBindMatricesAccessorId >= n_accessors)
      bad("a skin's matrices have no accessor");
    for (int j : skin.Joints)
      if (j < 0 || j >= static_cast<int>(m.Nodes.size())) bad("a skin joint is not a node");
  }
  for (const auto& animation : m.Animations)
    for (const auto& s : animation.Samplers)
      if (!accessorOk(int(s.Input)) || !accessorOk(int(s.Output))) bad("an animation has no data");
  for (const auto& node : m.Nodes) {
    for (int c : node.Children)
      if (c < 0 || c >= static_cast<int>(m.Nodes.size())) bad("a node's child is not a node");
    if (node.Mesh >= static_cast<int>(m.Meshes.size()) ||
        node.Skin >= static_cast<int>(m.Skins.size()))
      bad("a node's mesh or skin does not exist");
  }
}

}  // namespace sharksim::render::gltf
