#include "ui/jog/JogPage.hpp"

#include <QApplication>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QRadioButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/console/HoldToConfirmButton.hpp"
#include "ui/console/MachineClient.hpp"

namespace m3::ui {

double jogSpeedFraction(int sliderValue) {
    const double u = std::clamp(sliderValue, 0, 1000) / 1000.0;
    return std::max(1e-4, u * u);
}

namespace {

QString kindName(JogKind kind) {
    switch (kind) {
        case JogKind::Cable:
            return JogPage::tr("Cables");
        case JogKind::Leg:
            return JogPage::tr("Legs");
        case JogKind::CabinCartesian:
            return JogPage::tr("Cabin (x y z)");
        case JogKind::PlatformCartesian:
            return JogPage::tr("Platform (x y z)");
    }
    return {};
}

QString axisName(JogKind kind, int axis) {
    static const char* xyz[] = {"x", "y", "z"};
    switch (kind) {
        case JogKind::Cable:
            return JogPage::tr("Cable %1").arg(axis + 1);
        case JogKind::Leg:
            return JogPage::tr("Leg %1").arg(axis + 1);
        case JogKind::CabinCartesian:
            return JogPage::tr("Cabin %1").arg(QLatin1String(xyz[axis]));
        case JogKind::PlatformCartesian:
            return JogPage::tr("Platform %1").arg(QLatin1String(xyz[axis]));
    }
    return {};
}

QString millimetres(double metres) {
    return QString::number(metres * 1e3, 'f', 3);
}

}  // namespace

JogPage::JogPage(MachineClient& client, QWidget* parent) : QWidget(parent), client_(client) {
    setFocusPolicy(Qt::StrongFocus);
    auto* layout = new QVBoxLayout(this);

    auto* modeRow = new QHBoxLayout;
    enter_ = new HoldToConfirmButton(tr("Enter commissioning mode (hold)"), this);
    enter_->setObjectName(QStringLiteral("enterCommissioning"));
    enter_->setAccessibleName(enter_->text());
    enter_->setToolTip(
        tr("Jogs move single axes by hand. Only when homed and no observation "
           "runs. Press and hold to confirm"));
    leave_ = new QPushButton(tr("Leave commissioning mode"), this);
    leave_->setObjectName(QStringLiteral("leaveCommissioning"));
    leave_->setAccessibleName(leave_->text());
    leave_->setToolTip(tr("Back to operation: jogs are no longer possible (Ctrl+L)"));
    leave_->setShortcut(QKeySequence(QStringLiteral("Ctrl+L")));
    modeLabel_ = new QLabel(this);
    modeLabel_->setObjectName(QStringLiteral("commissioningState"));
    modeLabel_->setAccessibleName(tr("Commissioning mode state"));
    modeRow->addWidget(enter_);
    modeRow->addWidget(leave_);
    modeRow->addWidget(modeLabel_, 1);
    layout->addLayout(modeRow);

    auto* choose = new QHBoxLayout;
    kinds_ = new QButtonGroup(this);
    const JogKind kinds[] = {JogKind::Cable, JogKind::Leg, JogKind::CabinCartesian,
                             JogKind::PlatformCartesian};
    for (JogKind k : kinds) {
        auto* b = new QRadioButton(kindName(k), this);
        b->setObjectName(QStringLiteral("jogKind_%1").arg(toString(k)));
        b->setAccessibleName(tr("Jog %1").arg(kindName(k)));
        kinds_->addButton(b, static_cast<int>(k));
        choose->addWidget(b);
    }
    kinds_->button(static_cast<int>(kind_))->setChecked(true);
    choose->addSpacing(24);
    modes_ = new QButtonGroup(this);
    auto* cont = new QRadioButton(tr("Continuous"), this);
    cont->setObjectName(QStringLiteral("jogContinuous"));
    cont->setAccessibleName(tr("Continuous jog"));
    cont->setToolTip(tr("Moves while − or + is held (mouse, or the − / + keys)"));
    auto* incr = new QRadioButton(tr("Step"), this);
    incr->setObjectName(QStringLiteral("jogIncremental"));
    incr->setAccessibleName(tr("Incremental jog"));
    incr->setToolTip(tr("Moves one step per click"));
    modes_->addButton(cont, 0);
    modes_->addButton(incr, 1);
    cont->setChecked(true);
    choose->addWidget(cont);
    choose->addWidget(incr);
    step_ = new QComboBox(this);
    step_->setObjectName(QStringLiteral("jogStep"));
    step_->setAccessibleName(tr("Step size"));
    step_->setToolTip(tr("Step of an incremental jog (from the configuration)"));
    choose->addWidget(step_);
    choose->addStretch(1);
    layout->addLayout(choose);

    auto* speedRow = new QHBoxLayout;
    speed_ = new QSlider(Qt::Horizontal, this);
    speed_->setObjectName(QStringLiteral("jogSpeed"));
    speed_->setRange(1, 1000);
    speed_->setValue(300);
    speed_->setAccessibleName(tr("Jog speed"));
    speed_->setToolTip(tr("Jog speed: quadratic, fine at the slow end"));
    speedLabel_ = new QLabel(this);
    speedLabel_->setObjectName(QStringLiteral("jogSpeedText"));
    speedLabel_->setMinimumWidth(120);
    speedRow->addWidget(new QLabel(tr("Speed"), this));
    speedRow->addWidget(speed_, 1);
    speedRow->addWidget(speedLabel_);
    layout->addLayout(speedRow);

    auto* axes = new QGroupBox(tr("Axes: commanded beside actual (mm)"), this);
    auto* grid = new QGridLayout(axes);
    grid->addWidget(new QLabel(tr("Commanded"), axes), 0, 3);
    grid->addWidget(new QLabel(tr("Actual"), axes), 0, 4);
    for (int i = 0; i < 6; ++i) {
        axisName_[i] = new QLabel(axes);
        minus_[i] = new QPushButton(QStringLiteral("−"), axes);
        plus_[i] = new QPushButton(QStringLiteral("+"), axes);
        minus_[i]->setObjectName(QStringLiteral("jogMinus%1").arg(i));
        plus_[i]->setObjectName(QStringLiteral("jogPlus%1").arg(i));
        for (QPushButton* b : {minus_[i], plus_[i]}) {
            b->setMinimumSize(56, 34);
            b->setAutoRepeat(false);
        }
        commanded_[i] = new QLabel(axes);
        actual_[i] = new QLabel(axes);
        commanded_[i]->setObjectName(QStringLiteral("jogCommanded%1").arg(i));
        actual_[i]->setObjectName(QStringLiteral("jogActual%1").arg(i));
        grid->addWidget(axisName_[i], i + 1, 0);
        grid->addWidget(minus_[i], i + 1, 1);
        grid->addWidget(plus_[i], i + 1, 2);
        grid->addWidget(commanded_[i], i + 1, 3);
        grid->addWidget(actual_[i], i + 1, 4);
        for (int dir : {-1, 1}) {
            QPushButton* b = dir < 0 ? minus_[i] : plus_[i];
            connect(b, &QPushButton::pressed, this, [this, i, dir] {
                keyAxis_ = i;
                press(i, dir);
            });
            // A held button also releases when the window loses the focus (its focus-out):
            // the stop's reason says which it was.
            connect(b, &QPushButton::released, this,
                    [this] { release(isActiveWindow() ? tr("released") : tr("focus lost")); });
        }
    }
    layout->addWidget(axes);
    reason_ = new QLabel(this);
    reason_->setObjectName(QStringLiteral("jogReason"));
    reason_->setAccessibleName(tr("Jog reason"));
    reason_->setWordWrap(true);
    layout->addWidget(reason_);
    layout->addStretch(1);

    renew_.setInterval(
        std::max(20, static_cast<int>(client_.config().jog.deadmanS * 1000.0 / 3.0)));
    connect(&renew_, &QTimer::timeout, this,
            [this] { client_.send(service::Command::jogRenew(), tr("jog renew")); });
    connect(enter_, &HoldToConfirmButton::confirmed, this, [this] {
        const service::ServiceSnapshot& s = client_.snapshot();
        if (s.state != SupervisorState::Homed) {
            reason_->setText(tr("Commissioning mode needs the machine homed (it is %1)")
                                 .arg(QLatin1String(toString(s.state))));
            return;
        }
        if (s.queueRunning || s.activeId != 0) {
            reason_->setText(tr("Commissioning mode is not available while the queue runs"));
            return;
        }
        setCommissioning(true, tr("entered"));
    });
    connect(leave_, &QPushButton::clicked, this, [this] { setCommissioning(false, tr("left")); });
    connect(kinds_, &QButtonGroup::idClicked, this, [this](int id) {
        release(tr("kind changed"));
        kind_ = static_cast<JogKind>(id);
        rebuildAxes();
    });
    connect(modes_, &QButtonGroup::idClicked, this, [this](int id) {
        release(tr("mode changed"));
        continuous_ = id == 0;
        updateEnabled();
    });
    connect(speed_, &QSlider::valueChanged, this, [this] { rebuildAxes(); });
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget*) {
        if (heldAxis_ >= 0 && !isActiveWindow()) release(tr("focus lost"));
    });
    connect(qApp, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState st) {
        if (st != Qt::ApplicationActive) release(tr("focus lost"));
    });
    connect(&client_, &MachineClient::snapshotUpdated, this, &JogPage::onSnapshot);
    connect(&client_, &MachineClient::replied, this,
            [this](quint64, const QString& what, const service::CommandReply& reply) {
                if (reply.accepted || !what.startsWith(tr("jog"))) return;
                // A refused start or renewal: the core holds no jog of this page's (it
                // refused it, or ended it at a soft limit, on a state change, at the
                // deadman). Stop renewing; a refused renewal's "no continuous jog runs" would
                // only hide the core's own stop reason, shown from the snapshot.
                if (what != tr("jog stop")) {
                    renew_.stop();
                    heldAxis_ = -1;
                }
                if (what == tr("jog renew")) return;
                reason_->setText(QString::fromUtf8(reply.reason.c_str()));
            });
    rebuildAxes();
    setCommissioning(false, QString());
}

void JogPage::selectKind(JogKind kind) {
    kinds_->button(static_cast<int>(kind))->click();
}

void JogPage::setContinuous(bool continuous) {
    modes_->button(continuous ? 0 : 1)->click();
}

void JogPage::selectStepIndex(int index) {
    step_->setCurrentIndex(index);
}

void JogPage::rebuildAxes() {
    const JogConfig& jog = client_.config().jog;
    const int count = jogAxisCount(kind_);
    for (int i = 0; i < 6; ++i) {
        const bool shown = i < count;
        axisName_[i]->setVisible(shown);
        minus_[i]->setVisible(shown);
        plus_[i]->setVisible(shown);
        commanded_[i]->setVisible(shown);
        actual_[i]->setVisible(shown);
        if (!shown) continue;
        const QString name = axisName(kind_, i);
        axisName_[i]->setText(name);
        minus_[i]->setAccessibleName(tr("%1 minus").arg(name));
        plus_[i]->setAccessibleName(tr("%1 plus").arg(name));
        minus_[i]->setToolTip(tr("%1: shorter / towards −. Hold to move (or the − key)").arg(name));
        plus_[i]->setToolTip(tr("%1: longer / towards +. Hold to move (or the + key)").arg(name));
        commanded_[i]->setAccessibleName(tr("%1 commanded").arg(name));
        actual_[i]->setAccessibleName(tr("%1 actual").arg(name));
    }
    const int keep = step_->currentIndex();
    step_->clear();
    for (double s : jogSteps(jog, kind_)) step_->addItem(tr("%1 mm").arg(s * 1e3, 0, 'g', 3), s);
    step_->setCurrentIndex(std::clamp(keep, 0, step_->count() - 1));
    const double speed = jogSpeedFraction(speed_->value()) * jogMaxSpeed(jog, kind_);
    speedLabel_->setText(tr("%1 mm/s").arg(speed * 1e3, 0, 'g', 3));
    updateEnabled();
}

void JogPage::updateEnabled() {
    for (int i = 0; i < 6; ++i) {
        minus_[i]->setEnabled(commissioning_);
        plus_[i]->setEnabled(commissioning_);
    }
    step_->setEnabled(commissioning_ && !continuous_);
    speed_->setEnabled(commissioning_);
    leave_->setEnabled(commissioning_);
    const service::ServiceSnapshot& s = client_.snapshot();
    enter_->setEnabled(!commissioning_ && s.state == SupervisorState::Homed && !s.queueRunning);
}

void JogPage::setCommissioning(bool on, const QString& why) {
    if (!on) release(why.isEmpty() ? tr("commissioning mode left") : why);
    commissioning_ = on;
    modeLabel_->setText(on ? tr("COMMISSIONING MODE: jogs move the machine by hand")
                           : tr("Operation mode: jogs are locked") +
                                 (why.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(why)));
    modeLabel_->setStyleSheet(on ? QStringLiteral("color:#ffb000; font-weight:bold;") : QString());
    updateEnabled();
}

void JogPage::press(int axis, int direction) {
    if (!commissioning_) return;
    const double fraction = jogSpeedFraction(speed_->value());
    if (continuous_) {
        if (heldAxis_ >= 0) return;  // one jog at a time
        heldAxis_ = axis;
        heldDirection_ = direction;
        client_.send(
            service::Command::jogStart(JogRequest::continuous(kind_, axis, direction, fraction)),
            tr("jog %1 %2").arg(axisName(kind_, axis), direction > 0 ? "+" : "−"));
        renew_.start();
        return;
    }
    const double stepM = step_->currentData().toDouble() * direction;
    client_.send(service::Command::jogStart(JogRequest::increment(kind_, axis, stepM, fraction)),
                 tr("jog %1 step %2 mm").arg(axisName(kind_, axis)).arg(stepM * 1e3, 0, 'g', 3));
}

void JogPage::release(const QString& why) {
    renew_.stop();
    if (heldAxis_ < 0) return;
    heldAxis_ = -1;
    client_.send(service::Command::jogStop(why.toStdString()), tr("jog stop"));
}

void JogPage::keyPressEvent(QKeyEvent* event) {
    const int key = event->key();
    if (key == Qt::Key_Plus || key == Qt::Key_Minus || key == Qt::Key_Equal) {
        // Auto-repeat is the keyboard re-sending a held key: the jog is already moving.
        if (!event->isAutoRepeat()) press(keyAxis_, key == Qt::Key_Minus ? -1 : 1);
        event->accept();
        return;
    }
    if (key >= Qt::Key_1 && key <= Qt::Key_6 && event->modifiers() == Qt::NoModifier) {
        keyAxis_ = std::min(key - Qt::Key_1, jogAxisCount(kind_) - 1);
        event->accept();
        return;
    }
    QWidget::keyPressEvent(event);
}

void JogPage::keyReleaseEvent(QKeyEvent* event) {
    const int key = event->key();
    if (key == Qt::Key_Plus || key == Qt::Key_Minus || key == Qt::Key_Equal) {
        if (!event->isAutoRepeat()) release(tr("released"));
        event->accept();
        return;
    }
    QWidget::keyReleaseEvent(event);
}

void JogPage::hideEvent(QHideEvent* event) {
    release(tr("page left"));
    QWidget::hideEvent(event);
}

void JogPage::onSnapshot(const service::ServiceSnapshot& s) {
    // Any state change or alarm ends commissioning mode (the core has cancelled the jog).
    if (commissioning_ && (s.state != lastState_ || s.alarmsTotal != lastAlarms_)) {
        if (s.state != SupervisorState::Homed)
            setCommissioning(
                false, tr("the machine left Homed: %1").arg(QLatin1String(toString(s.state))));
        else if (s.alarmsTotal != lastAlarms_)
            setCommissioning(false, tr("alarm: %1").arg(QString::fromUtf8(s.newAlarms[0].c_str())));
    }
    lastState_ = s.state;
    lastAlarms_ = s.alarmsTotal;
    if (s.jog.reasonSequence != lastReason_) {
        lastReason_ = s.jog.reasonSequence;
        reason_->setText(QString::fromUtf8(s.jog.reason.c_str()));
    }
    showReadout(s);
    if (!commissioning_) updateEnabled();
}

void JogPage::showReadout(const service::ServiceSnapshot& s) {
    const JogStatus& j = s.jog;
    const int count = jogAxisCount(kind_);
    for (int i = 0; i < count; ++i) {
        QString c = QStringLiteral("—"), a = QStringLiteral("—");
        if (j.haveReadout && j.kind == kind_) {
            c = millimetres(j.commanded[i]);
            a = millimetres(j.actual[i]);
        } else if (kind_ == JogKind::Leg && s.legTargetsM.cwiseAbs().maxCoeff() > 0.0) {
            c = millimetres(s.legTargetsM[i]);  // zero: nothing commanded yet (before homing)
        }
        if (commanded_[i]->text() != c) commanded_[i]->setText(c);
        if (actual_[i]->text() != a) actual_[i]->setText(a);
    }
}

}  // namespace m3::ui
