#pragma once
// The console's status page: per cable the controller's tension and the winch's state, per leg
// its stroke and following error, the tracker (lock, rate, latency), the control loop (period,
// jitter, overruns), the planner (theta, spread, planning time, judge-and-wait's waits), the
// alarm list with acknowledge, the event log (persistent: ui/status/EventRecorder writes it,
// whatever page is shown; the page shows it), and in simulation a panel for the wind and for
// the simulators' faults.
//
// Everything comes from MachineClient::snapshotUpdated (at most 30 Hz): the page only sets
// texts of widgets made once (a text is set only when it changed). Commands go through
// MachineClient::send; the recorder writes every reply the client reports (this page's and
// every other page's) to the event log with its reason. The acknowledgements live in the
// machine service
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
#include "ui/status/EventRecorder.hpp"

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
    /// The client and the recorder (one per console) must outlive the page.
    StatusPage(MachineClient& client, EventRecorder& recorder, QWidget* parent = nullptr);
    ~StatusPage() override;

    /// Events shown from the recorder when the page opens.
    static constexpr int kShownEvents = 200;

  private:
    void build();
    QWidget* buildCables();
    QWidget* buildLegs();
    QWidget* buildFigures();
    QWidget* buildAlarms();
    QWidget* buildEvents();
    QWidget* buildSimulation();
    void onSnapshot(const service::ServiceSnapshot& s);
    void showEvent(const LoggedEvent& event);
    void showLogStatus();
    void acknowledgeSelected();
    void applyWind();
    void injectFault();
    void clearSelectedFault();
    void updateFaultForm();

    MachineClient& client_;
    EventRecorder& recorder_;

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

    // What the alarm rows show (their look is set again only when it changes).
    std::array<std::uint64_t, service::kSnapshotAlarmList> shownAlarm_{};
    std::array<int, service::kSnapshotAlarmList> shownAck_{};
    std::array<std::uint32_t, service::kSnapshotSimFaults> shownFault_{};
    bool windEdited_ = false;
};

}  // namespace m3::ui
