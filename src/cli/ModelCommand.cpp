// sharksim-cli model: the generated, rigged leopard shark as binary glTF 2.0 (.glb), for Blender
// or any other glTF tool (docs/shark-model.md).
#include <chrono>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "CommonOptions.h"
#include "core/shark/GltfWriter.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"
#include "core/util/AtomicFile.h"

namespace sharksim::cli {
namespace {

struct ModelFileArguments {
  std::string out;
  double body_length_m = 1.0;
  std::size_t vertices = 12000;
};

}  // namespace

Runner addModelCommand(CLI::App& app) {
  auto args = std::make_shared<ModelFileArguments>();
  CLI::App* command = app.add_subcommand(
      "model", "Write the generated leopard shark (mesh, colours, skeleton, skin weights) as .glb");
  command->add_option("--out", args->out, "Output .glb file; written atomically")->required();
  command
      ->add_option("--body-length", args->body_length_m,
                   "Total length of the shark, m (default 1.0, the thesis's model)")
      ->check(CLI::Range(0.01, 100.0));
  command
      ->add_option("--vertices", args->vertices,
                   "Approximate vertex count (default 12000; " + std::to_string(kMinSharkVertices) +
                       " to " + std::to_string(kMaxSharkVertices) + ")")
      ->check(CLI::Range(kMinSharkVertices, kMaxSharkVertices));
  return [args]() {
    const auto start = std::chrono::steady_clock::now();
    const Skeleton skeleton(args->body_length_m);
    const SharkMesh mesh = buildSkinnedSharkMesh(skeleton, args->vertices);
    const std::string glb = encodeGlb(mesh, skeleton);
    const double build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    AtomicFile output(args->out);
    output.stream().write(glb.data(), static_cast<std::streamsize>(glb.size()));
    output.commit();
    std::cout << args->out << ": " << mesh.vertexCount() << " vertices, " << mesh.triangleCount()
              << " triangles, " << skeleton.boneCount() << " bones, body length "
              << args->body_length_m << " m, " << glb.size() << " bytes (built in " << build_ms
              << " ms)\n";
    return kExitOk;
  };
}

}  // namespace sharksim::cli
