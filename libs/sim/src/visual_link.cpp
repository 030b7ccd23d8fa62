#include "ergon/sim/visual_link.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "ergon/base/display.h"
#include "ergon/base/error.h"
#include "ergon/ipc/child_process.h"
#include "ergon/ipc/simulation_endpoint.h"

namespace ergon::sim {

namespace {

// ergon-visual started for one IPC block and coupled over a private pipe directory. begin()
// and end() run on the peer thread, which outlives the process it starts: an offscreen
// ergon-visual ends itself when the thread that started it ends (ipc::endWithSessionOwner,
// PR_SET_PDEATHSIG), so that it never outlives a simulation that is killed.
class VisualExchange : public Exchange {
 public:
  explicit VisualExchange(VisualLaunch launch) : launch_(std::move(launch)) {}

  bool begin(const dae::IpcBlock& block, std::string& error) override {
    if (block.script.empty()) {
      error = "no \"script\" for the visualizer";
      return false;
    }
    try {
      endpoint_ = std::make_unique<ipc::SimulationEndpoint>();
      process_ = std::make_unique<ipc::ChildProcess>(commandLine(block.script), launch_.logFile);
    } catch (const Error& e) {
      error = e.what();
      return false;
    }
    // Wait for it to connect, but not for one that has exited already (a bad script, a
    // missing display): the child is watched as well as the pipe.
    ipc::ChildProcess& process = *process_;
    ipc::Status s = endpoint_->open(launch_.connectTimeout, [&process] {
      return process.running() ? std::string()
                               : "it " + process.exitDescription() + " before connecting";
    });
    if (s.ok())
      s = endpoint_->handshake(block.inputNames, block.returnNames, launch_.connectTimeout);
    if (!s.ok()) {
      error = programName() + " did not connect: " + s.message();
      return false;
    }
    returnCount_ = block.returnNames.size();
    return true;
  }

  bool exchange(double t, const std::vector<double>& sent, std::vector<double>& received,
                std::string& error) override {
    const ipc::Status s = endpoint_->exchange(t, sent, received, launch_.replyTimeout);
    if (s.ok()) return true;
    error = s.message();
    // A bad reply or an ERROR about this STEP fails this exchange only (docs/protocol.md,
    // section 6: the session goes on): the sample gets NaN and the next exchange is made. A
    // timeout, a closed pipe or a goodbye ends the coupling.
    const bool sessionGoesOn =
        (s.code() == ipc::StatusCode::ProtocolError || s.code() == ipc::StatusCode::PeerError) &&
        endpoint_->ready();
    if (!sessionGoesOn) return false;
    received.assign(returnCount_, std::nan(""));
    return true;
  }

  // An offscreen visualizer ends with the session; a window stays open for the user.
  void end() override {
    if (endpoint_) endpoint_->goodbye(std::chrono::milliseconds(1000));
    endpoint_.reset();
    if (!process_) return;
    if (interactive_) {
      process_->release();
    } else if (process_->wait(std::chrono::milliseconds(5000)) < 0) {
      process_->stop();
    }
    process_.reset();
  }

 private:
  // ergon-visual SCRIPT --pipe DIR [--offscreen] [arguments], under xvfb-run when it renders
  // without a display (a window, or snapshots: VTK renders through X also off screen).
  std::vector<std::string> commandLine(const std::string& script) {
    std::vector<std::string> argv;
    const bool display = displayAvailable();
    interactive_ = display && !launch_.offscreen;
    const bool snapshots = std::find(launch_.arguments.begin(), launch_.arguments.end(),
                                     "--snapshot") != launch_.arguments.end();
    if (!display && snapshots) {
      const char* path = std::getenv("PATH");
      bool xvfb = false;
      std::string dirs = path ? path : "/usr/bin:/bin";
      for (size_t at = 0; at <= dirs.size() && !xvfb;) {
        size_t colon = dirs.find(':', at);
        std::string dir =
            dirs.substr(at, colon == std::string::npos ? std::string::npos : colon - at);
        xvfb = !dir.empty() && access((dir + "/xvfb-run").c_str(), X_OK) == 0;
        at = colon == std::string::npos ? dirs.size() + 1 : colon + 1;
      }
      if (!xvfb)
        throw InputError(
            "there is no display ($DISPLAY is not set) and no xvfb-run to render offscreen "
            "(install the xvfb package)");
      argv = {"xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"};
    }
    argv.insert(argv.end(), {launch_.program, script, "--pipe", endpoint_->directory()});
    const std::string root = launch_.meshRoot.empty() ? visualMeshRoot(script) : launch_.meshRoot;
    if (!root.empty()) argv.insert(argv.end(), {"--mesh-root", root});
    if (!interactive_) argv.push_back("--offscreen");
    argv.insert(argv.end(), launch_.arguments.begin(), launch_.arguments.end());
    return argv;
  }

  // The program's file name for messages ("ergon-visual", or the one --visualizer names).
  std::string programName() const {
    return std::filesystem::path(launch_.program).filename().string();
  }

  VisualLaunch launch_;
  std::size_t returnCount_ = 0;  ///< values per answer, from the block
  std::unique_ptr<ipc::SimulationEndpoint> endpoint_;
  std::unique_ptr<ipc::ChildProcess> process_;
  bool interactive_ = false;
};

}  // namespace

void addPowerViewArguments(const PowerView& power, VisualLaunch& launch) {
  // The rates and the range mean nothing without the efforts.
  if (power.efforts.empty()) return;
  launch.arguments.insert(launch.arguments.end(), {"--power", power.efforts});
  if (!power.rates.empty())
    launch.arguments.insert(launch.arguments.end(), {"--power-rates", power.rates});
  if (!power.range.empty())
    launch.arguments.insert(launch.arguments.end(), {"--power-range", power.range});
}

std::string visualProgramBeside(const std::string& executable) {
  std::error_code ec;
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) self = std::filesystem::absolute(executable, ec);
  const std::filesystem::path beside = self.parent_path() / "ergon-visual";
  if (!ec && access(beside.c_str(), X_OK) == 0) return beside.string();
  return "ergon-visual";
}

std::string visualMeshRoot(const std::string& script) {
  std::filesystem::path dir = std::filesystem::path(script).parent_path();
  for (; !dir.empty() && dir != dir.root_path(); dir = dir.parent_path())
    if (dir.filename() == "models") return dir.parent_path().string();
  return "";
}

std::shared_ptr<Exchange> makeVisualExchange(const VisualLaunch& launch) {
  return std::make_shared<VisualExchange>(launch);
}

int coupleVisualizer(const dae::BuiltModel& model, const VisualLaunch& launch,
                     RunRequest& request) {
  int coupled = 0;
  for (const auto& block : model.ipcBlocks) {
    if (block.script.empty()) continue;
    request.exchanges[block.path] = makeVisualExchange(launch);
    ++coupled;
  }
  return coupled;
}

}  // namespace ergon::sim
