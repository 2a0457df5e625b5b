#pragma once
// Jogging for commissioning staff (issue 10), in a commissioning mode that the operator's pages
// cannot reach by accident: entered with a held press, only while the machine is homed and no
// observation runs; left with a click, and left by itself on any state change or alarm.
//
// Each cable's length, each leg, the cabin in global x/y/z (through the planner and statics)
// and the platform in local x/y/z (through IK). Continuous: moves while a −/+ button or key is
// held (renewed to the core well inside its deadman time, so a frozen console stops the
// machine), stops on release and on focus loss, ignores key auto-repeat. Incremental: one step
// of the configured sizes per click. The speed control is quadratic (fine at the slow end). The
// readout shows commanded beside actual. The core enforces the soft limits: its refusals and
// stop reasons are shown as it gives them.
#include <QButtonGroup>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QWidget>
#include <array>

#include "core/service/MachineLink.hpp"

namespace m3::ui {

class MachineClient;
class HoldToConfirmButton;

/// The speed control's 0..1000 onto the core's speed fraction: (v/1000)^2, at least 1e-4.
double jogSpeedFraction(int sliderValue);

class JogPage : public QWidget {
    Q_OBJECT
  public:
    explicit JogPage(MachineClient& client, QWidget* parent = nullptr);
    bool commissioning() const { return commissioning_; }
    /// Tests: the kind shown, continuous or incremental, the step chosen.
    void selectKind(JogKind kind);
    void setContinuous(bool continuous);
    void selectStepIndex(int index);
    QString reasonText() const { return reason_->text(); }

  protected:
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void hideEvent(QHideEvent* event) override;

  private:
    void onSnapshot(const service::ServiceSnapshot& s);
    void setCommissioning(bool on, const QString& why);
    void press(int axis, int direction);
    void release(const QString& why);
    void rebuildAxes();
    void updateEnabled();
    void showReadout(const service::ServiceSnapshot& s);

    MachineClient& client_;
    bool commissioning_ = false;
    JogKind kind_ = JogKind::Leg;
    bool continuous_ = true;
    /// The continuous jog held now (axis, -1 none) and its renewal.
    int heldAxis_ = -1;
    int heldDirection_ = 0;
    QTimer renew_;
    SupervisorState lastState_ = SupervisorState::EStop;
    std::int64_t lastAlarms_ = 0;
    std::uint64_t lastReason_ = 0;

    HoldToConfirmButton* enter_ = nullptr;
    QPushButton* leave_ = nullptr;
    QLabel* modeLabel_ = nullptr;
    QButtonGroup* kinds_ = nullptr;
    QButtonGroup* modes_ = nullptr;
    QComboBox* step_ = nullptr;
    QSlider* speed_ = nullptr;
    QLabel* speedLabel_ = nullptr;
    std::array<QLabel*, 6> axisName_{};
    std::array<QPushButton*, 6> minus_{};
    std::array<QPushButton*, 6> plus_{};
    std::array<QLabel*, 6> commanded_{};
    std::array<QLabel*, 6> actual_{};
    QLabel* reason_ = nullptr;
    int keyAxis_ = 0;  ///< the axis the keyboard jogs (the row last used)
};

}  // namespace m3::ui
