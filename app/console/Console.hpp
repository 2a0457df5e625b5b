#pragma once
// The operator console assembled: the machine service on the simulated world (the embedded
// default; hardware devices later, chosen by the configuration's `devices:`), the console's
// client to it, and the window with its pages. Shared by m3-console and the console's tests,
// so that the tests click through exactly what operators run.
#include <memory>
#include <optional>
#include <string>

#include "app/service/MachineService.hpp"
#include "core/sky/Catalogue.hpp"
#include "ui/console/MachineClient.hpp"
#include "ui/console/MainWindow.hpp"

namespace m3::ui {
class EventRecorder;
}

namespace m3::app {

struct ConsoleOptions {
    std::string configPath;          ///< empty: the shipped 50 m field model
    std::optional<double> utcUnixS;  ///< simulated UTC at start; the wall clock's by default
    /// Where the queue and the event log live (created when missing).
    std::string dataDir;
    std::uint64_t seed = 1;  ///< the simulated plant's differences and noise
    int realTimePriority = 20;
};

class Console {
  public:
    /// Throws std::exception with the reason (a malformed configuration names file and line).
    explicit Console(const ConsoleOptions& options);
    ~Console();
    ui::MainWindow& window() { return *window_; }
    MachineService& service() { return *service_; }
    ui::MachineClient& client() { return *client_; }
    const Config& config() const { return config_; }

  private:
    Config config_;
    sky::Catalogue catalogue_;
    std::unique_ptr<MachineService> service_;
    std::unique_ptr<ui::MachineClient> client_;
    std::unique_ptr<ui::EventRecorder> events_;
    std::unique_ptr<ui::MainWindow> window_;
};

/// The shipped 50 m configuration as found from the working directory or the source tree.
std::string defaultConsoleConfigPath();

}  // namespace m3::app
