#pragma once
// The console's status page: per cable the controller's tension and the winch's state, per leg
// its stroke and following error, the tracker (lock, rate, latency), the control loop (period,
// jitter, overruns), the planner (theta, spread, planning time, judge-and-wait's waits), the
// alarm list with acknowledge, the event log (persistent, ui/status/EventLog), and in
// simulation a panel for the wind and for the simulators' faults.
//
// Everything comes from MachineClient::snapshotUpdated (at most 30 Hz): the page only sets
// texts of widgets made once (a text is set only when it changed). Commands go through
// MachineClient::send; every reply the client reports (this page's and every other page's) is
// written to the event log with its reason. The acknowledgements live in the machine service
// (Command::acknowledge), so a list the operator acknowledged stays acknowledged whichever page
// or console shows it next.
#include <QString>
#include <QWidget>
#include <array>
#include <cstdint>
#include <memory>

#include "core/service/MachineLink.hpp"
#include "ui/console/MachineClient.hpp"
#include "ui/status/EventLog.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QTableWidget;

namespace m3::ui {

class StatusPage : public QWidget {
    Q_OBJECT
  public:
    /// `eventLogPath`: the event log's SQLite file (empty: defaultEventLogPath()). A file that
    /// cannot be opened leaves the page without persistence, saying why (eventLogError()).
    explicit StatusPage(MachineClient& client, const QString& eventLogPath = {},
                        QWidget* parent = nullptr);
    ~StatusPage() override;

    /// events.sqlite in the console's data folder (QStandardPaths::AppDataLocation), which is
    /// created when missing.
    static QString defaultEventLogPath();
    /// Events shown from the log when the page opens.
    static constexpr int kShownEvents = 200;

    /// Empty when the log is open; else why not (also shown above the log's view).
    const QString& eventLogError() const { return eventLogError_; }
    const EventLog* eventLog() const { return log_.get(); }

  private:
    void build();
    QWidget* buildCables();
    QWidget* buildLegs();
    QWidget* buildFigures();
    QWidget* buildAlarms();
    QWidget* buildEvents();
    QWidget* buildSimulation();
    void onSnapshot(const service::ServiceSnapshot& s);
    void onReply(quint64 id, const QString& what, const service::CommandReply& reply);
    void logEvent(double utcUnixS, EventKind kind, const QString& text);
    void showEvent(double utcUnixS, EventKind kind, const QString& text);
    void acknowledgeSelected();
    void applyWind();
    void injectFault();
    void clearSelectedFault();
    void updateFaultForm();

    MachineClient& client_;
    std::unique_ptr<EventLog> log_;
    QString eventLogError_;

    QTableWidget* cables_ = nullptr;
    QTableWidget* legs_ = nullptr;
    QLabel* trackerLock_ = nullptr;
    QLabel* trackerRate_ = nullptr;
    QLabel* trackerLatency_ = nullptr;
    QLabel* loopPeriod_ = nullptr;
    QLabel* loopJitter_ = nullptr;
    QLabel* loopOverruns_ = nullptr;
    QLabel* loopCycle_ = nullptr;
    QLabel* plannerTheta_ = nullptr;
    QLabel* plannerSpread_ = nullptr;
    QLabel* plannerTime_ = nullptr;
    QLabel* plannerWaits_ = nullptr;
    QLabel* machineState_ = nullptr;
    QTableWidget* alarms_ = nullptr;
    QLabel* unacknowledged_ = nullptr;
    QPushButton* acknowledge_ = nullptr;
    QPushButton* acknowledgeAll_ = nullptr;
    QTableWidget* events_ = nullptr;
    QLabel* logStatus_ = nullptr;

    QGroupBox* simulation_ = nullptr;
    QDoubleSpinBox* windSpeed_ = nullptr;
    QDoubleSpinBox* windDirection_ = nullptr;
    QDoubleSpinBox* windTurbulence_ = nullptr;
    QPushButton* applyWind_ = nullptr;
    QLabel* windNow_ = nullptr;
    QComboBox* faultDevice_ = nullptr;
    QComboBox* faultMode_ = nullptr;
    QComboBox* faultChannel_ = nullptr;
    QDoubleSpinBox* faultStart_ = nullptr;
    QDoubleSpinBox* faultDuration_ = nullptr;
    QComboBox* faultGarbage_ = nullptr;
    QDoubleSpinBox* faultBias_ = nullptr;
    QDoubleSpinBox* faultDrift_ = nullptr;
    QDoubleSpinBox* faultDelay_ = nullptr;
    QDoubleSpinBox* faultDrop_ = nullptr;
    QDoubleSpinBox* faultForce_ = nullptr;
    QPushButton* inject_ = nullptr;
    QTableWidget* faults_ = nullptr;
    QPushButton* clearFault_ = nullptr;
    QPushButton* clearAllFaults_ = nullptr;

    // What was seen last (logged once).
    bool haveState_ = false;
    SupervisorState lastState_ = SupervisorState::EStop;
    std::uint64_t lastAlarmLogged_ = 0;
    std::array<std::uint64_t, service::kSnapshotAlarmList> shownAlarm_{};
    std::array<int, service::kSnapshotAlarmList> shownAck_{};
    std::array<std::uint32_t, service::kSnapshotSimFaults> shownFault_{};
    bool windEdited_ = false;
};

}  // namespace m3::ui
