#include "ui/status/StatusPage.hpp"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QComboBox>
#include <QDateTime>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QTimeZone>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <set>

namespace m3::ui {
namespace {

constexpr int kMaxEventRows = 1000;

void setText(QLabel* label, const QString& text) {
    if (label->text() != text) label->setText(text);
}

/// Sets a cell's text, making the item once.
QTableWidgetItem* setCell(QTableWidget* table, int row, int column, const QString& text) {
    QTableWidgetItem* item = table->item(row, column);
    if (item == nullptr) {
        item = new QTableWidgetItem(text);
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        table->setItem(row, column, item);
    } else if (item->text() != text) {
        item->setText(text);
    }
    return item;
}

void name(QWidget* w, const char* objectName, const QString& accessible, const QString& tip) {
    w->setObjectName(QString::fromLatin1(objectName));
    w->setAccessibleName(accessible);
    w->setToolTip(tip);
}

QString utcText(double utcUnixS) {
    return QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::llround(utcUnixS * 1e3)),
                                          QTimeZone::utc())
        .toString(QStringLiteral("yyyy-MM-dd hh:mm:ss.zzz"));
}

QTableWidget* makeTable(int rows, const QStringList& headers) {
    auto* t = new QTableWidget(rows, static_cast<int>(headers.size()));
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->setVisible(rows > 0 && rows <= 6);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->horizontalHeader()->setStretchLastSection(true);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    if (rows > 0)  // the six cables or legs: as tall as their rows
        t->setFixedHeight(t->horizontalHeader()->sizeHint().height() +
                          t->verticalHeader()->length() + 2 * t->frameWidth() + 4);
    // The corner button (select all) is a control too.
    for (QAbstractButton* corner : t->findChildren<QAbstractButton*>()) {
        corner->setAccessibleName(StatusPage::tr("Select all rows"));
        corner->setToolTip(StatusPage::tr("Select every row of the table"));
    }
    return t;
}

QDoubleSpinBox* spin(double min, double max, double value, int decimals, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(min, max);
    s->setDecimals(decimals);
    s->setValue(value);
    if (!suffix.isEmpty()) s->setSuffix(suffix);
    return s;
}

QString deviceText(service::SimFaultDevice d) {
    switch (d) {
        case service::SimFaultDevice::CableDrives:
            return StatusPage::tr("cable drives");
        case service::SimFaultDevice::StewartController:
            return StatusPage::tr("Stewart controller");
        case service::SimFaultDevice::PoseTracker:
            return StatusPage::tr("laser tracker");
    }
    return {};
}

QString modeText(service::SimFaultMode m) {
    switch (m) {
        case service::SimFaultMode::Off:
            return StatusPage::tr("off (no answer)");
        case service::SimFaultMode::Stuck:
            return StatusPage::tr("stuck");
        case service::SimFaultMode::Garbage:
            return StatusPage::tr("garbage");
        case service::SimFaultMode::Wrong:
            return StatusPage::tr("wrong (offset)");
        case service::SimFaultMode::Delayed:
            return StatusPage::tr("delayed");
        case service::SimFaultMode::Intermittent:
            return StatusPage::tr("intermittent");
        case service::SimFaultMode::WinchFault:
            return StatusPage::tr("winch drive fault");
        case service::SimFaultMode::LegOverload:
            return StatusPage::tr("leg overload");
        case service::SimFaultMode::BeamBreak:
            return StatusPage::tr("beam break");
    }
    return {};
}

QString lockText(std::uint8_t lock) {
    switch (lock) {
        case 0:
            return StatusPage::tr("locked");
        case 1:
            return StatusPage::tr("beam broken");
        default:
            return StatusPage::tr("searching");
    }
}

QString severityText(AlarmSeverity s) {
    switch (s) {
        case AlarmSeverity::Warning:
            return StatusPage::tr("warning");
        case AlarmSeverity::Hold:
            return StatusPage::tr("hold");
        case AlarmSeverity::Fault:
            return StatusPage::tr("fault");
        case AlarmSeverity::Emergency:
            return StatusPage::tr("emergency");
    }
    return {};
}

}  // namespace

StatusPage::StatusPage(MachineClient& client, EventRecorder& recorder, QWidget* parent)
    : QWidget(parent), client_(client), recorder_(recorder) {
    setObjectName(QStringLiteral("statusPage"));
    setAccessibleName(tr("Status"));
    build();
    const std::deque<LoggedEvent>& recent = recorder_.recent();
    const std::size_t skip =
        recent.size() > static_cast<std::size_t>(kShownEvents) ? recent.size() - kShownEvents : 0;
    for (std::size_t k = skip; k < recent.size(); ++k) showEvent(recent[k]);
    showLogStatus();
    connect(&recorder_, &EventRecorder::recorded, this, &StatusPage::showEvent);
    connect(&recorder_, &EventRecorder::errorChanged, this, &StatusPage::showLogStatus);
    connect(&client_, &MachineClient::snapshotUpdated, this, &StatusPage::onSnapshot);
    if (client_.haveSnapshot()) onSnapshot(client_.snapshot());
}

void StatusPage::showLogStatus() {
    if (recorder_.persistent()) {
        setText(logStatus_, tr("Event log: %1").arg(recorder_.path()));
        logStatus_->setStyleSheet(QString());
    } else {
        setText(logStatus_, tr("Event log not kept (%1)").arg(recorder_.error()));
        logStatus_->setStyleSheet(QStringLiteral("color: #b00000; font-weight: bold;"));
    }
}

StatusPage::~StatusPage() = default;

void StatusPage::build() {
    auto* content = new QWidget;
    auto* grid = new QGridLayout(content);
    auto* left = new QVBoxLayout;
    auto* right = new QVBoxLayout;
    left->addWidget(buildCables());
    left->addWidget(buildLegs());
    left->addWidget(buildFigures());
    left->addStretch(1);
    right->addWidget(buildAlarms());
    right->addWidget(buildEvents());
    right->addWidget(buildSimulation());
    grid->addLayout(left, 0, 0);
    grid->addLayout(right, 0, 1);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setWidget(content);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(scroll);
}

QWidget* StatusPage::buildCables() {
    auto* box = new QGroupBox(tr("Cables and winches"));
    cables_ = makeTable(kCableCount, {tr("Tension (N)"), tr("Drive"), tr("Fault"), tr("Moving"),
                                      tr("Pending pulses")});
    name(cables_, "statusCables", tr("Cables and winches"),
         tr("Per cable: the controller's tension (its plan's, as the supervisor checks it), "
            "the winch drive powered, its fault bits, whether it moves, the pulses the card "
            "still has to emit"));
    QStringList rows;
    for (int i = 0; i < kCableCount; ++i) rows << tr("Cable %1").arg(i + 1);
    cables_->setVerticalHeaderLabels(rows);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(cables_);
    return box;
}

QWidget* StatusPage::buildLegs() {
    auto* box = new QGroupBox(tr("Platform legs"));
    legs_ = makeTable(kLegCount, {tr("Stroke (m)"), tr("Setpoint (m)"), tr("Following error (mm)"),
                                  tr("Fault bits")});
    name(legs_, "statusLegs", tr("Platform legs"),
         tr("Per leg: the measured length (joint to joint), the last setpoint the supervisor "
            "passed, setpoint minus measured, the motion controller's fault bits"));
    QStringList rows;
    for (int i = 0; i < kLegCount; ++i) rows << tr("Leg %1").arg(i + 1);
    legs_->setVerticalHeaderLabels(rows);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(legs_);
    return box;
}

QWidget* StatusPage::buildFigures() {
    auto* box = new QGroupBox(tr("Machine, tracker, loop and planner"));
    auto* form = new QFormLayout(box);
    const auto add = [&](QLabel*& label, const char* objectName, const QString& caption,
                         const QString& tip) {
        label = new QLabel(tr("–"));
        name(label, objectName, caption, tip);
        form->addRow(caption, label);
    };
    add(machineState_, "machineState", tr("State"), tr("The supervisor's state and its reason"));
    add(trackerLock_, "trackerLock", tr("Tracker lock"),
        tr("The laser tracker's lock on the cabin's target"));
    add(trackerRate_, "trackerRate", tr("Tracker rate"),
        tr("Measurements per second (locked samples) against the configured rate"));
    add(trackerLatency_, "trackerLatency", tr("Tracker latency"),
        tr("Newest sample: delivery minus measurement time, and its age"));
    add(loopPeriod_, "loopPeriod", tr("Loop period"),
        tr("Mean period of the control loop against its nominal period"));
    add(loopJitter_, "loopJitter", tr("Loop jitter"),
        tr("|period - nominal| at the 99th percentile and at most"));
    add(loopOverruns_, "loopOverruns", tr("Loop overruns"),
        tr("Cycles that started more than 1.5 periods after the previous one"));
    add(loopCycle_, "loopCycle", tr("Cycle time"),
        tr("The cycle's own computation (world and controller), 99th percentile and maximum"));
    add(plannerTheta_, "plannerTheta", tr("Planner θ"),
        tr("The newest plan's rotation theta and the coarse point it is for"));
    add(plannerSpread_, "plannerSpread", tr("Tension spread"),
        tr("The newest plan's max - min cabin-end tension, and its range"));
    add(plannerTime_, "plannerTime", tr("Planning time"),
        tr("Wall time the planner took for the newest plan"));
    add(plannerWaits_, "plannerWaits", tr("Judge-and-wait"),
        tr("Waits at synchronised points so far: count, total, longest, and the current one"));
    return box;
}

QWidget* StatusPage::buildAlarms() {
    auto* box = new QGroupBox(tr("Alarms"));
    alarms_ = makeTable(0, {tr("#"), tr("Time (UTC)"), tr("Severity"), tr("Axis"), tr("Condition"),
                            tr("Acknowledged"), tr("Alarm")});
    name(alarms_, "alarmList", tr("Alarm list"),
         tr("The newest alarms, newest first; unacknowledged ones in bold red"));
    alarms_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    for (int c = 0; c + 1 < alarms_->columnCount(); ++c)
        alarms_->horizontalHeader()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
    unacknowledged_ = new QLabel;
    name(unacknowledged_, "unacknowledgedAlarms", tr("Unacknowledged alarms"),
         tr("Alarms nobody has acknowledged yet"));
    acknowledge_ = new QPushButton(tr("Acknowledge"));
    name(acknowledge_, "acknowledgeButton", tr("Acknowledge selected alarms"),
         tr("Acknowledge the selected alarms (kept by the machine service)"));
    acknowledgeAll_ = new QPushButton(tr("Acknowledge all"));
    name(acknowledgeAll_, "acknowledgeAllButton", tr("Acknowledge all alarms"),
         tr("Acknowledge every alarm raised so far"));
    connect(acknowledge_, &QPushButton::clicked, this, &StatusPage::acknowledgeSelected);
    connect(acknowledgeAll_, &QPushButton::clicked, this, [this] {
        client_.send(service::Command::acknowledgeAll(), tr("acknowledge all alarms"));
    });
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(unacknowledged_);
    buttons->addStretch();
    buttons->addWidget(acknowledge_);
    buttons->addWidget(acknowledgeAll_);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(alarms_);
    layout->addLayout(buttons);
    return box;
}

QWidget* StatusPage::buildEvents() {
    auto* box = new QGroupBox(tr("Event log"));
    events_ = makeTable(0, {tr("Time (UTC)"), tr("Kind"), tr("Event")});
    name(events_, "eventLog", tr("Event log"),
         tr("Commands with their replies, alarms and state changes, kept across restarts"));
    logStatus_ = new QLabel;
    logStatus_->setWordWrap(true);
    name(logStatus_, "eventLogStatus", tr("Event log file"), tr("Where the event log is kept"));
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(logStatus_);
    layout->addWidget(events_);
    return box;
}

QWidget* StatusPage::buildSimulation() {
    simulation_ = new QGroupBox(tr("Simulation"));
    name(simulation_, "simulationPanel", tr("Simulation"),
         tr("The simulated plant's wind and the simulators' faults (simulation only)"));
    auto* layout = new QVBoxLayout(simulation_);

    auto* wind = new QFormLayout;
    windSpeed_ = spin(0.0, 40.0, 0.0, 2, tr(" m/s"));
    name(windSpeed_, "windSpeed", tr("Wind mean speed"), tr("Mean wind speed at the cabin"));
    windDirection_ = spin(-360.0, 360.0, 0.0, 1, tr(" °"));
    name(windDirection_, "windDirection", tr("Wind direction"),
         tr("Azimuth from global X towards Y the wind blows towards"));
    windTurbulence_ = spin(0.0, 1.0, 0.15, 2, QString());
    name(windTurbulence_, "windTurbulence", tr("Wind gusts"),
         tr("Turbulence intensity: the gusts' standard deviation over the mean speed"));
    applyWind_ = new QPushButton(tr("Set wind"));
    name(applyWind_, "applyWindButton", tr("Set wind"), tr("Give the plant this wind now"));
    windNow_ = new QLabel;
    name(windNow_, "windNow", tr("Wind now"), tr("The plant's wind now (mean and gusts)"));
    wind->addRow(tr("Wind speed"), windSpeed_);
    wind->addRow(tr("Direction"), windDirection_);
    wind->addRow(tr("Gusts"), windTurbulence_);
    wind->addRow(windNow_, applyWind_);
    connect(applyWind_, &QPushButton::clicked, this, &StatusPage::applyWind);
    connect(windSpeed_, &QDoubleSpinBox::valueChanged, this, [this] { windEdited_ = true; });
    layout->addLayout(wind);

    auto* form = new QFormLayout;
    faultDevice_ = new QComboBox;
    for (auto d : {service::SimFaultDevice::CableDrives, service::SimFaultDevice::StewartController,
                   service::SimFaultDevice::PoseTracker})
        faultDevice_->addItem(deviceText(d), static_cast<int>(d));
    name(faultDevice_, "faultDevice", tr("Fault device"), tr("The simulated device to fault"));
    faultMode_ = new QComboBox;
    name(faultMode_, "faultMode", tr("Fault mode"), tr("What the device does wrong"));
    faultChannel_ = new QComboBox;
    faultChannel_->addItem(tr("all"), service::kSimAllChannels);
    for (int i = 0; i < 6; ++i) faultChannel_->addItem(QString::number(i + 1), i);
    name(faultChannel_, "faultChannel", tr("Fault channel"),
         tr("The winch or leg (1-6), or all; whole-device modes act on all"));
    faultStart_ = spin(0.0, 3600.0, 0.0, 1, tr(" s"));
    name(faultStart_, "faultStart", tr("Fault start"), tr("Seconds from now"));
    faultDuration_ = spin(0.0, 3600.0, 0.0, 1, tr(" s"));
    faultDuration_->setSpecialValueText(tr("until cleared"));
    name(faultDuration_, "faultDuration", tr("Fault duration"),
         tr("How long the fault acts; 0: until cleared"));
    faultGarbage_ = new QComboBox;
    faultGarbage_->addItem(tr("NaN / corrupt frame"),
                           static_cast<int>(service::SimGarbageKind::NotANumber));
    faultGarbage_->addItem(tr("out of range"),
                           static_cast<int>(service::SimGarbageKind::OutOfRange));
    name(faultGarbage_, "faultGarbage", tr("Garbage kind"), tr("garbage: what the feedback holds"));
    faultBias_ = spin(-1e6, 1e6, 0.0, 4, QString());
    name(faultBias_, "faultBias", tr("Fault bias"),
         tr("wrong: offset in encoder counts (drives, legs) or metres (tracker)"));
    faultDrift_ = spin(-1e6, 1e6, 0.0, 4, tr(" /s"));
    name(faultDrift_, "faultDrift", tr("Fault drift"), tr("wrong: offset added per second"));
    faultDelay_ = spin(0.0, 1.0, 0.1, 3, tr(" s"));
    name(faultDelay_, "faultDelay", tr("Fault delay"), tr("delayed: extra delay, up to 1 s"));
    faultDrop_ = spin(0.0, 1.0, 0.5, 2, QString());
    name(faultDrop_, "faultDrop", tr("Fault drop fraction"),
         tr("intermittent: the fraction of calls or samples lost"));
    faultForce_ = spin(0.0, 1e5, 0.0, 0, tr(" N"));
    faultForce_->setSpecialValueText(tr("2 × overload limit"));
    name(faultForce_, "faultForce", tr("Fault force"), tr("leg overload: force added"));
    inject_ = new QPushButton(tr("Inject fault"));
    name(inject_, "injectFaultButton", tr("Inject fault"), tr("Inject this fault now"));
    form->addRow(tr("Device"), faultDevice_);
    form->addRow(tr("Mode"), faultMode_);
    form->addRow(tr("Channel"), faultChannel_);
    form->addRow(tr("Start after"), faultStart_);
    form->addRow(tr("Duration"), faultDuration_);
    form->addRow(tr("Garbage"), faultGarbage_);
    form->addRow(tr("Bias"), faultBias_);
    form->addRow(tr("Drift"), faultDrift_);
    form->addRow(tr("Delay"), faultDelay_);
    form->addRow(tr("Drop fraction"), faultDrop_);
    form->addRow(tr("Force"), faultForce_);
    form->addRow(QString(), inject_);
    layout->addLayout(form);
    connect(faultDevice_, &QComboBox::currentIndexChanged, this, &StatusPage::updateFaultForm);
    connect(faultMode_, &QComboBox::currentIndexChanged, this, [this] { updateFaultForm(); });
    connect(inject_, &QPushButton::clicked, this, &StatusPage::injectFault);

    faults_ = makeTable(0, {tr("Id"), tr("Device"), tr("Mode"), tr("Channel"), tr("Start (s)"),
                            tr("Duration (s)"), tr("Now")});
    name(faults_, "activeFaults", tr("Simulator faults"),
         tr("Faults acting now or scheduled, on the simulated devices"));
    clearFault_ = new QPushButton(tr("Clear"));
    name(clearFault_, "clearFaultButton", tr("Clear selected fault"),
         tr("Clear the selected fault"));
    clearAllFaults_ = new QPushButton(tr("Clear all"));
    name(clearAllFaults_, "clearAllFaultsButton", tr("Clear all faults"),
         tr("Clear every simulator fault"));
    connect(clearFault_, &QPushButton::clicked, this, &StatusPage::clearSelectedFault);
    connect(clearAllFaults_, &QPushButton::clicked, this, [this] {
        client_.send(service::Command::clearAllFaults(), tr("clear all simulator faults"));
    });
    layout->addWidget(faults_);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch();
    buttons->addWidget(clearFault_);
    buttons->addWidget(clearAllFaults_);
    layout->addLayout(buttons);

    updateFaultForm();
    simulation_->setVisible(client_.link().simulated());
    return simulation_;
}

void StatusPage::updateFaultForm() {
    using service::SimFaultDevice;
    using service::SimFaultMode;
    const auto device = static_cast<SimFaultDevice>(faultDevice_->currentData().toInt());
    // The modes this device has (drivers/sim/FaultSpec.hpp).
    std::vector<SimFaultMode> modes = {SimFaultMode::Off,     SimFaultMode::Stuck,
                                       SimFaultMode::Garbage, SimFaultMode::Wrong,
                                       SimFaultMode::Delayed, SimFaultMode::Intermittent};
    if (device == SimFaultDevice::CableDrives) modes.push_back(SimFaultMode::WinchFault);
    if (device == SimFaultDevice::StewartController) modes.push_back(SimFaultMode::LegOverload);
    if (device == SimFaultDevice::PoseTracker) modes.push_back(SimFaultMode::BeamBreak);
    if (faultMode_->count() != static_cast<int>(modes.size()) ||
        faultMode_->itemData(faultMode_->count() - 1).toInt() != static_cast<int>(modes.back())) {
        const QVariant keep = faultMode_->currentData();
        const QSignalBlocker block(faultMode_);
        faultMode_->clear();
        for (SimFaultMode m : modes) faultMode_->addItem(modeText(m), static_cast<int>(m));
        const int again = faultMode_->findData(keep);
        faultMode_->setCurrentIndex(again >= 0 ? again : 0);
    }
    const auto mode = static_cast<SimFaultMode>(faultMode_->currentData().toInt());
    const bool wholeDevice = device == SimFaultDevice::PoseTracker || mode == SimFaultMode::Off ||
                             mode == SimFaultMode::Delayed || mode == SimFaultMode::Intermittent ||
                             mode == SimFaultMode::BeamBreak;
    faultChannel_->setEnabled(!wholeDevice);
    if (wholeDevice) faultChannel_->setCurrentIndex(0);
    faultGarbage_->setEnabled(mode == SimFaultMode::Garbage);
    faultBias_->setEnabled(mode == SimFaultMode::Wrong);
    faultDrift_->setEnabled(mode == SimFaultMode::Wrong);
    faultDelay_->setEnabled(mode == SimFaultMode::Delayed);
    faultDrop_->setEnabled(mode == SimFaultMode::Intermittent);
    faultForce_->setEnabled(mode == SimFaultMode::LegOverload);
}

void StatusPage::injectFault() {
    service::SimFault f;
    f.device = static_cast<service::SimFaultDevice>(faultDevice_->currentData().toInt());
    f.mode = static_cast<service::SimFaultMode>(faultMode_->currentData().toInt());
    f.channel = faultChannel_->isEnabled() ? faultChannel_->currentData().toInt()
                                           : service::kSimAllChannels;
    f.startAfterS = faultStart_->value();
    f.durationS = faultDuration_->value() > 0.0 ? faultDuration_->value()
                                                : std::numeric_limits<double>::infinity();
    f.garbage = static_cast<service::SimGarbageKind>(faultGarbage_->currentData().toInt());
    f.bias = faultBias_->value();
    f.driftPerS = faultDrift_->value();
    f.delayS = faultDelay_->value();
    f.dropFraction = faultDrop_->value();
    f.forceN = faultForce_->value();
    const QString channel = f.channel == service::kSimAllChannels
                                ? tr("all channels")
                                : tr("channel %1").arg(f.channel + 1);
    client_.send(
        service::Command::injectFault(f),
        tr("inject fault: %1, %2, %3").arg(deviceText(f.device), modeText(f.mode), channel));
}

void StatusPage::clearSelectedFault() {
    std::set<int> rows;
    for (const QTableWidgetItem* item : faults_->selectedItems()) rows.insert(item->row());
    for (int row : rows) {
        const QTableWidgetItem* id = faults_->item(row, 0);
        if (id == nullptr) continue;
        client_.send(service::Command::clearFault(id->text().toUInt()),
                     tr("clear simulator fault %1").arg(id->text()));
    }
}

void StatusPage::applyWind() {
    service::SimWind w;
    w.meanSpeedMPerS = windSpeed_->value();
    w.towardsAzimuthDeg = windDirection_->value();
    w.turbulenceIntensity = windTurbulence_->value();
    client_.send(service::Command::setWind(w), tr("set wind: %1 m/s towards %2°, gusts %3")
                                                   .arg(w.meanSpeedMPerS, 0, 'f', 2)
                                                   .arg(w.towardsAzimuthDeg, 0, 'f', 1)
                                                   .arg(w.turbulenceIntensity, 0, 'f', 2));
}

void StatusPage::acknowledgeSelected() {
    std::set<int> rows;
    for (const QTableWidgetItem* item : alarms_->selectedItems()) rows.insert(item->row());
    for (int row : rows) {
        const QTableWidgetItem* seq = alarms_->item(row, 0);
        if (seq == nullptr) continue;
        client_.send(service::Command::acknowledge(seq->text().toLongLong()),
                     tr("acknowledge alarm %1").arg(seq->text()));
    }
}

void StatusPage::showEvent(const LoggedEvent& e) {
    if (events_->rowCount() >= kMaxEventRows) events_->removeRow(0);
    const int row = events_->rowCount();
    events_->insertRow(row);
    setCell(events_, row, 0, utcText(e.utcUnixS));
    setCell(events_, row, 1, QString::fromLatin1(toString(e.kind)));
    setCell(events_, row, 2, QString::fromStdString(e.text));
    events_->scrollToBottom();
}

void StatusPage::onSnapshot(const service::ServiceSnapshot& s) {
    const Config& config = client_.config();
    setText(machineState_, s.stopReason.empty()
                               ? QString::fromLatin1(toString(s.state))
                               : tr("%1 (%2)").arg(QString::fromLatin1(toString(s.state)),
                                                   QString::fromUtf8(s.stopReason.c_str())));

    // Cables and winches.
    for (int i = 0; i < kCableCount; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const service::WinchStatus& w = s.winches[k];
        // Without a plan the controller knows no tension (the supervisor checks the window's
        // middle then): say so rather than show that number as if it were one.
        QTableWidgetItem* t = setCell(
            cables_, i, 0,
            s.tensionFromPlan ? QString::number(s.cableTensionN[k], 'f', 1) : tr("— (no plan)"));
        const bool outside = s.tensionFromPlan && (s.cableTensionN[k] < config.cable.minTensionN ||
                                                   s.cableTensionN[k] > config.cable.maxTensionN);
        t->setForeground(outside ? QBrush(Qt::red) : QBrush());
        setCell(cables_, i, 1, w.enabled ? tr("on") : tr("off"));
        QTableWidgetItem* f =
            setCell(cables_, i, 2, w.fault ? tr("fault 0x%1").arg(w.faultBits, 0, 16) : tr("ok"));
        f->setForeground(w.fault ? QBrush(Qt::red) : QBrush());
        setCell(cables_, i, 3, w.moving ? tr("moving") : tr("still"));
        setCell(cables_, i, 4, QString::number(w.pendingPulses));
    }
    // Legs.
    for (int i = 0; i < kLegCount; ++i) {
        const service::LegStatus& l = s.legs[static_cast<std::size_t>(i)];
        setCell(legs_, i, 0, l.known ? QString::number(l.lengthM, 'f', 5) : tr("unknown"));
        setCell(legs_, i, 1, QString::number(l.targetM, 'f', 5));
        setCell(legs_, i, 2, l.known ? QString::number(1e3 * l.followingErrorM, 'f', 3) : tr("–"));
        setCell(legs_, i, 3, l.faultBits != 0 ? tr("0x%1").arg(l.faultBits, 0, 16) : tr("none"));
    }
    // Tracker, loop, planner.
    setText(trackerLock_, s.tracker.answering ? lockText(s.tracker.lock) : tr("not answering"));
    setText(trackerRate_, tr("%1 Hz (configured %2 Hz)")
                              .arg(s.tracker.rateHz, 0, 'f', 1)
                              .arg(s.tracker.configuredRateHz, 0, 'f', 0));
    setText(trackerLatency_, tr("%1 ms (age %2 ms)")
                                 .arg(s.tracker.latencyMs, 0, 'f', 2)
                                 .arg(s.tracker.ageMs, 0, 'f', 1));
    setText(loopPeriod_, tr("%1 ms (nominal %2 ms)")
                             .arg(s.timing.periodMsMean, 0, 'f', 3)
                             .arg(1e3 * s.controlPeriodS, 0, 'f', 3));
    setText(loopJitter_, tr("p99 %1 ms, max %2 ms")
                             .arg(s.timing.jitterMsP99, 0, 'f', 3)
                             .arg(s.timing.jitterMsMax, 0, 'f', 3));
    setText(loopOverruns_, tr("%1 of %2 cycles").arg(s.timing.overruns).arg(s.timing.cycles));
    setText(loopCycle_, tr("p99 %1 µs, max %2 µs")
                            .arg(s.timing.cycleUsP99, 0, 'f', 0)
                            .arg(s.timing.cycleUsMax, 0, 'f', 0));
    const service::PlannerStatus& p = s.planner;
    setText(plannerTheta_, p.havePlan ? tr("%1° (point %2)").arg(p.thetaDeg, 0, 'f', 3).arg(p.index)
                                      : tr("no plan"));
    setText(plannerSpread_, p.havePlan ? tr("%1 N (%2 … %3 N)")
                                             .arg(p.spreadN, 0, 'f', 1)
                                             .arg(p.minTensionN, 0, 'f', 1)
                                             .arg(p.maxTensionN, 0, 'f', 1)
                                       : tr("–"));
    setText(plannerTime_, p.havePlan
                              ? tr("%1 ms%2")
                                    .arg(p.planMs, 0, 'f', 2)
                                    .arg(p.usedGlobalFallback ? tr(" (global search)") : QString())
                              : tr("–"));
    setText(plannerWaits_,
            tr("%1 waits, %2 s in all, longest %3 s%4")
                .arg(p.waitCount)
                .arg(p.totalWaitS, 0, 'f', 2)
                .arg(p.longestWaitS, 0, 'f', 2)
                .arg(p.waiting ? tr("; waiting %1 s").arg(p.currentWaitS, 0, 'f', 2) : QString()));

    // Alarms, newest first; unacknowledged ones stand out.
    if (alarms_->rowCount() != s.alarmListCount) alarms_->setRowCount(s.alarmListCount);
    for (int row = 0; row < s.alarmListCount; ++row) {
        const auto k = static_cast<std::size_t>(s.alarmListCount - 1 - row);
        const service::AlarmEntry& a = s.alarmList[k];
        const int ack = a.acknowledged ? 1 : 0;
        const bool changed = shownAlarm_[static_cast<std::size_t>(row)] != a.sequence ||
                             shownAck_[static_cast<std::size_t>(row)] != ack;
        setCell(alarms_, row, 0, QString::number(a.sequence));
        setCell(alarms_, row, 1, utcText(a.utcUnixS));
        setCell(alarms_, row, 2, severityText(a.severity));
        setCell(alarms_, row, 3, a.axis > 0 ? QString::number(a.axis) : tr("–"));
        setCell(alarms_, row, 4, a.active ? tr("present") : tr("gone"));
        setCell(alarms_, row, 5, a.acknowledged ? tr("yes") : tr("no"));
        setCell(alarms_, row, 6, QString::fromUtf8(a.text.c_str()));
        if (changed) {
            for (int c = 0; c < alarms_->columnCount(); ++c) {
                QTableWidgetItem* item = alarms_->item(row, c);
                QFont font = item->font();
                font.setBold(!a.acknowledged);
                item->setFont(font);
                item->setForeground(a.acknowledged ? QBrush() : QBrush(QColor(0xb0, 0, 0)));
                item->setBackground(a.acknowledged ? QBrush() : QBrush(QColor(0xff, 0xe0, 0xe0)));
            }
            shownAlarm_[static_cast<std::size_t>(row)] = a.sequence;
            shownAck_[static_cast<std::size_t>(row)] = ack;
        }
    }
    setText(unacknowledged_, tr("%n unacknowledged", nullptr, s.unacknowledgedAlarms));
    unacknowledged_->setStyleSheet(s.unacknowledgedAlarms > 0
                                       ? QStringLiteral("color: #b00000; font-weight: bold;")
                                       : QString());

    // Simulation.
    if (!client_.link().simulated()) return;
    if (!windEdited_) {
        const QSignalBlocker a(windSpeed_), b(windDirection_), c(windTurbulence_);
        windSpeed_->setValue(s.plantWind.meanSpeedMPerS);
        windDirection_->setValue(s.plantWind.towardsAzimuthDeg);
        windTurbulence_->setValue(s.plantWind.turbulenceIntensity);
        windEdited_ = true;
    }
    setText(windNow_, tr("now %1 m/s (mean %2 m/s)")
                          .arg(s.plantWindVelocityMPerS.head<2>().norm(), 0, 'f', 2)
                          .arg(s.plantWind.meanSpeedMPerS, 0, 'f', 2));
    if (faults_->rowCount() != s.simFaultCount) faults_->setRowCount(s.simFaultCount);
    for (int row = 0; row < s.simFaultCount; ++row) {
        const service::SimFaultEntry& f = s.simFaults[static_cast<std::size_t>(row)];
        setCell(faults_, row, 0, QString::number(f.id));
        setCell(faults_, row, 1, deviceText(f.fault.device));
        setCell(faults_, row, 2, modeText(f.fault.mode));
        setCell(faults_, row, 3,
                f.fault.channel == service::kSimAllChannels ? tr("all")
                                                            : QString::number(f.fault.channel + 1));
        setCell(faults_, row, 4, QString::number(f.fault.startAfterS, 'f', 1));
        setCell(faults_, row, 5,
                std::isfinite(f.fault.durationS) ? QString::number(f.fault.durationS, 'f', 1)
                                                 : tr("until cleared"));
        setCell(faults_, row, 6, f.acting ? tr("acting") : tr("scheduled"));
    }
}

}  // namespace m3::ui
