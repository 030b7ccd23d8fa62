// ergon-visual: shows the robot of a visual script (docs/visual-script.md) from its STL parts,
// on screen or off screen, posed by hand or coupled to a simulation over the ergon-ipc pipes
// (docs/protocol.md). Exit status: 0 done, 1 failure at run time, 2 bad command line, script
// or mesh.

#include <csignal>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "command_line.h"
#include "ergon/base/display.h"
#include "ergon/base/error.h"
#include "ergon/ipc/session_owner.h"
#include "ergon/scene/joint_values.h"
#include "ergon/scene/pose.h"
#include "ergon/scene/script_parser.h"
#include "offscreen_session.h"
#include "part_meshes.h"
#include "render_module.h"
#include "results_file.h"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitInput = 2;

}  // namespace

int main(int argc, char** argv) {
  using namespace ergon;
  // The command line.
  visual::Options options;
  try {
    options = visual::parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n" << visual::usage();
    return kExitInput;
  }
  if (options.help) {
    std::cout << visual::usage();
    return 0;
  }

  // Coupled off screen, we are the simulation's: end with it (SIGTERM when the process that
  // started us ends), and at once if it has ended already. A window stays the user's.
  if (!options.pipe.empty() && options.offscreen &&
      ipc::endWithSessionOwner(options.pipe, SIGTERM) == ipc::OwnerTie::OwnerGone) {
    std::cerr << "ergon-visual: the simulation of '" << options.pipe << "' has ended" << std::endl;
    return kExitFailure;
  }

  // The script and the initial joint values.
  scene::Scene scene;
  std::vector<double> joints;
  std::vector<visual::Results> results;  // the --replay files, in order
  try {
    scene::ScriptOptions scriptOptions;
    scriptOptions.meshRoot = options.meshRoot;
    scene = scene::parseScript(options.script, scriptOptions);
    const int count = scene::valueCount(scene);
    joints = options.joints.empty() ? scene::homeValues(scene) : options.joints;
    if (static_cast<int>(joints.size()) != count)
      throw InputError("ergon-visual: --joints: the script '" + options.script + "' has " +
                       std::to_string(scene.jointCount()) + " joints" +
                       (count == scene.jointCount()
                            ? ""
                            : " of " + std::to_string(count) + " values (docs/visual-script.md)") +
                       ", " + std::to_string(joints.size()) + " values given");
    // Every replayed file, read whole before anything is shown: a column per value.
    const std::vector<std::string> names = scene::valueNames(scene);
    if (!options.power.empty() && count != scene.jointCount())
      throw InputError("ergon-visual: --power: the script '" + options.script +
                       "' has ball or free joints, which have no drive to colour by");
    if (!options.power.empty() && options.power.size() != names.size())
      throw InputError("ergon-visual: --power: the script '" + options.script + "' has " +
                       std::to_string(names.size()) + " joints, " +
                       std::to_string(options.power.size()) + " effort columns given");
    for (const std::string& file : options.replay) {
      // Only the first run is coloured by power: only its file needs the effort columns.
      results.push_back(visual::readResults(
          file, names, results.empty() ? options.power : std::vector<std::string>{}));
      if (results.back().byPosition)
        std::cerr << "ergon-visual: " << file
                  << ": no column is named after a joint; replaying the first " << names.size()
                  << " columns after t" << std::endl;
    }
  } catch (const InputError& e) {
    std::cerr << e.what() << std::endl;
    return kExitInput;
  }

  // Rendering needs an X display on this VTK build, also off screen.
  const bool renders = !options.offscreen || !options.snapshot.empty();
  if (renders && !displayAvailable()) {
    std::cerr << "ergon-visual: no X display (DISPLAY is not set); this VTK build renders "
                 "only through X, also off screen: run under 'xvfb-run -a'"
              << std::endl;
    return kExitFailure;
  }

  // The mode. Meshes are read when the view is made: their errors are input errors too. A
  // window's meshes are read on a worker from now on, while the renderer's libraries load
  // and the window opens (part_meshes.h).
  try {
    std::unique_ptr<visual::PartMeshReader> meshes;
    if (!options.offscreen)
      meshes = std::make_unique<visual::PartMeshReader>(scene, visual::Detail::CoarseFirst);
    if (!options.replay.empty())
      return options.offscreen
                 ? visual::renderModule().runReplayOffscreen(options, scene, results)
                 : visual::renderModule().runReplayInteractive(options, scene, results, *meshes);
    if (!options.offscreen)
      return visual::renderModule().runInteractive(options, scene, joints, *meshes);
    if (options.pipe.empty()) return visual::runSnapshot(options, scene, joints);
    return visual::runCoupledOffscreen(options, scene);
  } catch (const InputError& e) {
    std::cerr << e.what() << std::endl;
    return kExitInput;
  } catch (const Error& e) {
    std::cerr << e.what() << std::endl;
    return kExitFailure;
  }
}
