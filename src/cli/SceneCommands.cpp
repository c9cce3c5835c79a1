#include "SceneCommands.h"

namespace sharksim::cli {

NamedRunners addSceneCommands(CLI::App& app, const std::string& /*argv0*/) {
  return {{"render", addRenderCommand(app)}, {"video", addVideoCommand(app)}};
}

}  // namespace sharksim::cli
