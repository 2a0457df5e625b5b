#include "ui/console/StateStrip.hpp"

#include <QHBoxLayout>
#include <QStyle>
#include <QVBoxLayout>

#include "ui/console/HoldToConfirmButton.hpp"
#include "ui/console/MachineClient.hpp"

namespace m3::ui {

ChainStage chainStage(SupervisorState state) {
    switch (state) {
        case SupervisorState::EStop:
        case SupervisorState::Fault:
            return ChainStage::EStop;
        case SupervisorState::Disabled:
            return ChainStage::Disabled;
        case SupervisorState::Enabled:
            return ChainStage::Enabled;
        case SupervisorState::Homed:
            return ChainStage::Homed;
        case SupervisorState::Ready:
            return ChainStage::Ready;
        case SupervisorState::Preadjusting:
        case SupervisorState::Tracking:
        case SupervisorState::Holding:
            return ChainStage::Observing;
    }
    return ChainStage::EStop;
}

ValidActions validActions(SupervisorState state, bool homingInProgress) {
    ValidActions a;
    using S = SupervisorState;
    a.reset = state == S::EStop || state == S::Fault;
    a.enable = state == S::Disabled;
    a.disable =
        (state == S::Enabled || state == S::Homed || state == S::Ready) && !homingInProgress;
    a.home = (state == S::Enabled && !homingInProgress) || state == S::Homed || state == S::Ready;
    a.hold = state == S::Preadjusting || state == S::Tracking;
    a.resume = state == S::Holding;
    a.abort = state == S::Ready || state == S::Preadjusting || state == S::Tracking ||
              state == S::Holding;
    return a;
}

namespace {

QPushButton* makeButton(QWidget* parent, const char* objectName) {
    auto* b = new QPushButton(parent);
    b->setObjectName(QLatin1String(objectName));
    b->setMinimumHeight(30);
    return b;
}

}  // namespace

StateStrip::StateStrip(MachineClient& client, QWidget* parent) : QWidget(parent), client_(client) {
    setObjectName(QStringLiteral("stateStrip"));
    // The lit stage stands out under any theme (or none): the application's theme may restyle
    // these, never remove them.
    setStyleSheet(QStringLiteral(
        "QLabel[lit=\"false\"] { border:1px solid palette(mid); border-radius:4px; padding:6px; }"
        "QLabel[lit=\"true\"] { background:#2e9b50; color:white; border:1px solid #1f7a3c;"
        " border-radius:4px; padding:6px; font-weight:bold; }"
        "QLabel[alarm=\"true\"] { background:#b01818; color:white; border:1px solid #ff5050; }"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* row = new QHBoxLayout;
    outer->addLayout(row);
    for (std::size_t i = 0; i < stages_.size(); ++i) {
        stages_[i] = new QLabel(this);
        stages_[i]->setObjectName(QStringLiteral("stage%1").arg(i));
        stages_[i]->setAlignment(Qt::AlignCenter);
        stages_[i]->setMinimumWidth(76);
        stages_[i]->setProperty("lit", false);
        row->addWidget(stages_[i]);
        if (i + 1 < stages_.size()) {
            auto* arrow = new QLabel(QStringLiteral("\u2192"), this);
            arrow->setAccessibleName(QStringLiteral(" "));
            row->addWidget(arrow);
        }
    }
    row->addStretch(1);
    auto* actions = new QHBoxLayout;
    outer->addLayout(actions);
    reset_ = makeButton(this, "resetButton");
    enable_ = makeButton(this, "enableButton");
    disable_ = makeButton(this, "disableButton");
    home_ = new HoldToConfirmButton(QString(), this);
    home_->setObjectName(QStringLiteral("homeButton"));
    home_->setMinimumHeight(30);
    hold_ = makeButton(this, "holdButton");
    resume_ = makeButton(this, "resumeButton");
    abort_ = new HoldToConfirmButton(QString(), this);
    abort_->setObjectName(QStringLiteral("abortButton"));
    abort_->setMinimumHeight(30);
    for (QWidget* w :
         std::initializer_list<QWidget*>{reset_, enable_, disable_, home_, hold_, resume_, abort_})
        actions->addWidget(w);
    reason_ = new QLabel(this);
    reason_->setObjectName(QStringLiteral("stateReason"));
    reason_->setWordWrap(true);
    reason_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    actions->addWidget(reason_, 1);

    connect(reset_, &QPushButton::clicked, this,
            [this] { send(OperatorCommand::Reset, tr("reset")); });
    connect(enable_, &QPushButton::clicked, this,
            [this] { send(OperatorCommand::Enable, tr("enable")); });
    connect(disable_, &QPushButton::clicked, this,
            [this] { send(OperatorCommand::Disable, tr("disable")); });
    connect(home_, &HoldToConfirmButton::confirmed, this,
            [this] { send(OperatorCommand::Home, tr("home")); });
    // Hold, resume and abort act on the running observation through the runner when one runs
    // (it knows the sky and takes the segment up where the sky is on resume).
    connect(hold_, &QPushButton::clicked, this, [this] {
        client_.send(service::Command::queueAction(service::QueueAction::Hold), tr("hold"));
    });
    connect(resume_, &QPushButton::clicked, this, [this] {
        client_.send(service::Command::queueAction(service::QueueAction::Resume), tr("resume"));
    });
    connect(abort_, &HoldToConfirmButton::confirmed, this, [this] {
        client_.send(service::Command::queueAction(service::QueueAction::Abort), tr("abort"));
    });
    connect(&client_, &MachineClient::snapshotUpdated, this, &StateStrip::onSnapshot);
    connect(&client_, &MachineClient::replied, this,
            [this](quint64, const QString& what, const service::CommandReply& reply) {
                onReply(what, reply);
            });
    retranslate();
    onSnapshot(client_.snapshot());
}

void StateStrip::retranslate() {
    const QString names[] = {tr("E-stop"), tr("Disabled"), tr("Enabled"),
                             tr("Homed"),  tr("Ready"),    tr("Observing")};
    for (std::size_t i = 0; i < stages_.size(); ++i) {
        stages_[i]->setText(names[i]);
        stages_[i]->setAccessibleName(tr("Machine stage %1").arg(names[i]));
    }
    reset_->setText(tr("Reset"));
    reset_->setToolTip(tr("Release the e-stop latch or clear a fault (Ctrl+R)"));
    reset_->setShortcut(QKeySequence(QStringLiteral("Ctrl+R")));
    enable_->setText(tr("Enable"));
    enable_->setToolTip(tr("Power the drives (Ctrl+E)"));
    enable_->setShortcut(QKeySequence(QStringLiteral("Ctrl+E")));
    disable_->setText(tr("Disable"));
    disable_->setToolTip(tr("Drives off, brakes on (Ctrl+D)"));
    disable_->setShortcut(QKeySequence(QStringLiteral("Ctrl+D")));
    home_->setText(tr("Home (hold)"));
    home_->setToolTip(
        tr("Home the winches and legs: the machine moves. Press and hold to confirm"));
    hold_->setText(tr("Hold"));
    hold_->setToolTip(tr("Hold the running observation where it is (Ctrl+H)"));
    hold_->setShortcut(QKeySequence(QStringLiteral("Ctrl+H")));
    resume_->setText(tr("Resume"));
    resume_->setToolTip(tr("Resume the held observation where the sky is now (Ctrl+U)"));
    resume_->setShortcut(QKeySequence(QStringLiteral("Ctrl+U")));
    abort_->setText(tr("Abort (hold)"));
    abort_->setToolTip(tr("Abort the running observation. Press and hold to confirm"));
    for (QPushButton* b : {reset_, enable_, disable_, static_cast<QPushButton*>(home_), hold_,
                           resume_, static_cast<QPushButton*>(abort_)})
        b->setAccessibleName(b->text());
    reason_->setAccessibleName(tr("Machine state reason"));
}

QString StateStrip::currentStageText() const {
    return lit_ >= 0 ? stages_[static_cast<std::size_t>(lit_)]->text() : QString();
}

void StateStrip::onSnapshot(const service::ServiceSnapshot& s) {
    const int lit = static_cast<int>(chainStage(s.state));
    if (lit != lit_) {
        lit_ = lit;
        for (std::size_t i = 0; i < stages_.size(); ++i) {
            const bool on = static_cast<int>(i) == lit;
            stages_[i]->setProperty("lit", on);
            stages_[i]->setProperty("alarm", on && i == 0);
            stages_[i]->style()->unpolish(stages_[i]);
            stages_[i]->style()->polish(stages_[i]);
        }
    }
    const bool running = client_.haveSnapshot() && s.running && !s.failed;
    const ValidActions a = validActions(s.state, s.homingInProgress);
    reset_->setEnabled(running && a.reset);
    enable_->setEnabled(running && a.enable);
    disable_->setEnabled(running && a.disable);
    home_->setEnabled(running && a.home);
    hold_->setEnabled(running && a.hold);
    resume_->setEnabled(running && a.resume);
    abort_->setEnabled(running && a.abort);

    QString why;
    if (s.failed)
        why = tr("The control loop stopped: %1").arg(QString::fromUtf8(s.failure.c_str()));
    else if (s.state == SupervisorState::EStop || s.state == SupervisorState::Fault ||
             s.state == SupervisorState::Holding)
        why = QString::fromUtf8(s.stopReason.c_str());
    else if (s.homingInProgress)
        why = tr("Homing the winches and legs…");
    // A refusal stays shown until the state changes (it explains the click just made).
    if (!refusal_.isEmpty() && s.state != refusalState_) refusal_.clear();
    const QString text = refusal_.isEmpty() ? why : refusal_;
    if (reason_->text() != text) reason_->setText(text);
}

void StateStrip::onReply(const QString& what, const service::CommandReply& reply) {
    if (reply.accepted) return;
    refusal_ = tr("%1 refused: %2").arg(what, QString::fromUtf8(reply.reason.c_str()));
    refusalState_ = client_.snapshot().state;
    reason_->setText(refusal_);
}

void StateStrip::send(OperatorCommand command, const QString& what) {
    client_.send(service::Command::operatorCommand(command), what);
}

}  // namespace m3::ui
