#include "app/console/Console.hpp"

#include <QVBoxLayout>
#include <chrono>
#include <filesystem>

#include "core/config/ConfigLoader.hpp"
#include "core/sky/Catalogue.hpp"
#include "drivers/sim/SimSettingsLoader.hpp"
#include "ui/console/OperatePage.hpp"
#include "ui/console/SettingsPage.hpp"
#include "ui/jog/JogPage.hpp"
#include "ui/observations/ObservationsPage.hpp"
#include "ui/plots/PlotsPage.hpp"
#include "ui/replay/ReplayPage.hpp"
#include "ui/replay/ReplayPlotFrames.hpp"
#include "ui/status/EventRecorder.hpp"
#include "ui/status/StatusPage.hpp"

namespace m3::app {

std::string defaultConsoleConfigPath() {
    const std::filesystem::path local = "resources/config/fast50m.yaml";
    if (std::filesystem::exists(local)) return local.string();
    return std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
}

namespace {
double wallUtcNow() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
        .count();
}
}  // namespace

Console::Console(const ConsoleOptions& options) {
    const std::string path =
        options.configPath.empty() ? defaultConsoleConfigPath() : options.configPath;
    config_ = loadConfig(path);
    std::filesystem::create_directories(options.dataDir);
    MachineServiceOptions service;
    service.session.seed = options.seed;
    service.utcStartUnixS = options.utcUnixS.value_or(wallUtcNow());
    service.queuePath = (std::filesystem::path(options.dataDir) / "queue.sqlite").string();
    service.realTimePriority = options.realTimePriority;
    service_ = std::make_unique<MachineService>(config_, sim::loadSimSettings(path), service);
    service_->start();
    client_ = std::make_unique<ui::MachineClient>(*service_);
    window_ = std::make_unique<ui::MainWindow>(*client_);
    const QString about =
        QObject::tr(
            "Configuration %1 (%2). Devices: simulated (seed %3). Queue and event log in %4.\n"
            "Keys: F1 e-stop from anywhere; Ctrl+R reset; Ctrl+E enable; Ctrl+D disable; "
            "Ctrl+H hold; Ctrl+U resume; Alt+1… pages; Ctrl+1…3 camera presets.")
            .arg(QString::fromStdString(config_.name), QString::fromStdString(path))
            .arg(options.seed)
            .arg(QString::fromStdString(options.dataDir));
    catalogue_.load(sky::defaultCataloguePath());
    auto* observations = new ui::ObservationsPage(*client_, catalogue_);
    QObject::connect(
        observations, &ui::ObservationsPage::previewPath, &window_->operatePage(),
        [this](const std::vector<Vec3>& points) { window_->operatePage().setPathAhead(points); });
    window_->addPage(QStringLiteral("observations"), observations, QObject::tr("Observations"));
    events_ = std::make_unique<ui::EventRecorder>(
        *client_, QString::fromStdString(
                      (std::filesystem::path(options.dataDir) / "events.sqlite").string()));
    window_->addPage(QStringLiteral("status"), new ui::StatusPage(*client_, *events_),
                     QObject::tr("Status"));
    window_->addPage(QStringLiteral("jog"), new ui::JogPage(*client_), QObject::tr("Jog"));
    auto* replay = new ui::ReplayPage();
    auto* replayPlots = new ui::PlotsPage(replay);
    replayPlots->setObjectName(QStringLiteral("replayPlots"));
    replayPlots->setWindowSeconds(ui::PlotsPage::kWholeRun);
    replayPlots->setTensionLimits(config_.cable.minTensionN, config_.cable.maxTensionN);
    replayPlots->setStrokeLimits(config_.stewart.legMinM, config_.stewart.legMaxM);
    if (auto* area = qobject_cast<QVBoxLayout*>(replay->plotArea()->layout()))
        area->insertWidget(0, replayPlots, 1);  // above the page's cursor-time label
    QObject::connect(replay, &ui::ReplayPage::seriesLoaded, replayPlots,
                     [replayPlots](const ui::ReplaySeries& series, double, double) {
                         replayPlots->clear();
                         const std::vector<ui::PlotFrame> frames = ui::replayPlotFrames(series);
                         replayPlots->appendMany(frames);
                         replayPlots->redrawNow();
                     });
    window_->addPage(QStringLiteral("replay"), replay, QObject::tr("Replay"));
    window_->addPage(QStringLiteral("settings"), new ui::SettingsPage(about),
                     QObject::tr("Settings"));
}

Console::~Console() {
    // The window and the client first (they hold references to the service), then the
    // machine: stop() e-stops it and joins its threads.
    window_.reset();
    events_.reset();
    client_.reset();
    service_->stop();
}

}  // namespace m3::app
