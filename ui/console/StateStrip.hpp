#pragma once
// The machine's chain as a strip, always visible (issue 10): E-stop -> reset -> enabled ->
// homed -> ready -> observing, the current stage lit, and beside it only the actions the
// supervisor would accept now (Supervisor.hpp's transitions). The core still decides: a click
// that a state change overtook comes back refused, and the refusal is shown here. Hazardous
// actions (home: the machine moves; abort: an observation is lost) are press-and-hold.
#include <QLabel>
#include <QPushButton>
#include <QWidget>
#include <array>

#include "core/service/MachineLink.hpp"

namespace m3::ui {

class MachineClient;
class HoldToConfirmButton;

/// The strip's stages, left to right.
enum class ChainStage { EStop, Disabled, Enabled, Homed, Ready, Observing };
ChainStage chainStage(SupervisorState state);

/// Which of the strip's actions the supervisor accepts in a state (the enabled buttons).
struct ValidActions {
    bool reset = false, enable = false, disable = false, home = false;
    bool hold = false, resume = false, abort = false;
};
ValidActions validActions(SupervisorState state, bool homingInProgress);

class StateStrip : public QWidget {
    Q_OBJECT
  public:
    explicit StateStrip(MachineClient& client, QWidget* parent = nullptr);
    /// Text of the lit stage (tests, accessibility).
    QString currentStageText() const;
    QString reasonText() const { return reason_->text(); }

  private:
    void onSnapshot(const service::ServiceSnapshot& snapshot);
    void onReply(const QString& what, const service::CommandReply& reply);
    void send(OperatorCommand command, const QString& what);
    void retranslate();

    MachineClient& client_;
    std::array<QLabel*, 6> stages_{};
    QPushButton* reset_ = nullptr;
    QPushButton* enable_ = nullptr;
    QPushButton* disable_ = nullptr;
    HoldToConfirmButton* home_ = nullptr;
    QPushButton* hold_ = nullptr;
    QPushButton* resume_ = nullptr;
    HoldToConfirmButton* abort_ = nullptr;
    QLabel* reason_ = nullptr;
    int lit_ = -1;
    QString refusal_;
    SupervisorState refusalState_ = SupervisorState::EStop;
};

}  // namespace m3::ui
