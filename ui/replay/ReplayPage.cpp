#include "ui/replay/ReplayPage.hpp"

#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QSlider>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "ui/replay/ReplayFigureText.hpp"
#include "ui/scene/SceneView.hpp"

namespace m3::ui {
namespace {

// Playback redraws at about 25 Hz of wall time, whatever the speed.
constexpr int kPlaybackTickMs = 40;
constexpr int kMsPerS = 1000;

enum FigureColumn { kFigureName, kFigureValue, kFigureUnit, kFigureWindow, kFigureColumns };

QString unitText(const std::string& unit) {
    return unit == "us" ? QStringLiteral("µs") : QString::fromStdString(unit);
}

}  // namespace

ReplayPage::ReplayPage(QWidget* parent, std::unique_ptr<SceneView> view)
    : QWidget(parent), playClock_(std::make_unique<QElapsedTimer>()) {
    setObjectName(QStringLiteral("replayPage"));
    setAccessibleName(tr("Replay of a recorded run"));
    buildLayout(std::move(view));
    addShortcuts();
    playTimer_ = new QTimer(this);
    playTimer_->setInterval(kPlaybackTickMs);
    connect(playTimer_, &QTimer::timeout, this, &ReplayPage::advancePlayback);
}

ReplayPage::~ReplayPage() = default;

void ReplayPage::buildLayout(std::unique_ptr<SceneView> view) {
    auto* top = new QVBoxLayout(this);

    auto* openRow = new QHBoxLayout;
    open_ = new QPushButton(tr("Open…"), this);
    open_->setAccessibleName(tr("Open a run record"));
    open_->setToolTip(tr("Open a recorded run (run.sqlite) to replay (Ctrl+O)"));
    connect(open_, &QPushButton::clicked, this, &ReplayPage::chooseRun);
    status_ = new QLabel(tr("No run open."), this);
    status_->setObjectName(QStringLiteral("replayStatus"));
    status_->setAccessibleName(tr("Replay status"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    openRow->addWidget(open_);
    openRow->addWidget(status_, 1);
    top->addLayout(openRow);

    auto* info = new QFormLayout;
    const auto infoLabel = [this](const QString& accessibleName) {
        auto* label = new QLabel(QStringLiteral("—"), this);
        label->setAccessibleName(accessibleName);
        label->setTextInteractionFlags(Qt::TextSelectableByMouse);
        return label;
    };
    runName_ = infoLabel(tr("Run name"));
    runConfig_ = infoLabel(tr("Run configuration"));
    runStart_ = infoLabel(tr("Run start (UTC)"));
    runDuration_ = infoLabel(tr("Run duration"));
    runNotes_ = infoLabel(tr("Record notes"));
    runNotes_->setWordWrap(true);
    info->addRow(tr("Run:"), runName_);
    info->addRow(tr("Configuration:"), runConfig_);
    info->addRow(tr("Start (UTC):"), runStart_);
    info->addRow(tr("Duration:"), runDuration_);
    info->addRow(tr("Record:"), runNotes_);
    top->addLayout(info);

    auto* split = new QSplitter(Qt::Horizontal, this);
    view_ = view ? std::move(view) : createSceneView(split);
    view_->widget()->setAccessibleName(tr("3D view of the machine at the replayed time"));
    split->addWidget(view_->widget());
    figures_ = new QTableWidget(0, kFigureColumns, split);
    figures_->setObjectName(QStringLiteral("replayFigures"));
    figures_->setAccessibleName(tr("Run figures, recomputed from the record"));
    figures_->setToolTip(
        tr("The run's figures computed from its record with the summary's "
           "definitions; hover a value for its full precision"));
    figures_->setHorizontalHeaderLabels({tr("Figure"), tr("Value"), tr("Unit"), tr("Window")});
    figures_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    figures_->verticalHeader()->setVisible(false);
    figures_->setWordWrap(false);
    for (int column : {kFigureName, kFigureValue, kFigureUnit})
        figures_->horizontalHeader()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
    figures_->horizontalHeader()->setStretchLastSection(true);
    figures_->setMinimumWidth(560);
    split->addWidget(figures_);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    top->addWidget(split, 3);

    // The integrator's plots go here, above the cursor's time.
    auto* plots = new QFrame(this);
    plots->setObjectName(QStringLiteral("replayPlotArea"));
    plots->setAccessibleName(tr("Plots of the recorded run"));
    plots->setFrameShape(QFrame::StyledPanel);
    plots->setMinimumHeight(120);
    auto* plotLayout = new QVBoxLayout(plots);
    cursorLabel_ = new QLabel(tr("Cursor: —"), plots);
    cursorLabel_->setObjectName(QStringLiteral("replayCursor"));
    cursorLabel_->setAccessibleName(tr("Plot cursor time"));
    plotLayout->addStretch(1);
    plotLayout->addWidget(cursorLabel_);
    plotArea_ = plots;
    top->addWidget(plots, 2);

    auto* transport = new QHBoxLayout;
    play_ = new QPushButton(tr("Play"), this);
    play_->setAccessibleName(tr("Play or pause the replay"));
    play_->setToolTip(tr("Play or pause the replay (Space)"));
    play_->setEnabled(false);
    connect(play_, &QPushButton::clicked, this, &ReplayPage::togglePlay);
    speedBox_ = new QComboBox(this);
    speedBox_->addItem(tr("1×"), 1.0);
    speedBox_->addItem(tr("10×"), 10.0);
    speedBox_->setAccessibleName(tr("Replay speed"));
    speedBox_->setToolTip(tr("Replay speed against the recorded time (1: 1×, 0: 10×)"));
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this](int index) { setSpeed(speedBox_->itemData(index).toDouble()); });
    slider_ = new QSlider(Qt::Horizontal, this);
    slider_->setObjectName(QStringLiteral("replayTime"));
    slider_->setAccessibleName(tr("Replayed time"));
    slider_->setToolTip(
        tr("Scrub through the run (Left/Right: 0.1 s, Page Up/Down: 1 s, "
           "Home/End: start/end)"));
    slider_->setSingleStep(static_cast<int>(kStepS * kMsPerS));
    slider_->setPageStep(kMsPerS);
    slider_->setEnabled(false);
    connect(slider_, &QSlider::valueChanged, this, &ReplayPage::onSliderMoved);
    timeReadout_ = new QLabel(tr("—"), this);
    timeReadout_->setObjectName(QStringLiteral("replayTimeReadout"));
    timeReadout_->setAccessibleName(tr("Replayed time readout"));
    timeReadout_->setMinimumWidth(260);
    transport->addWidget(play_);
    transport->addWidget(speedBox_);
    transport->addWidget(slider_, 1);
    transport->addWidget(timeReadout_);
    top->addLayout(transport);
}

void ReplayPage::addShortcuts() {
    const auto bind = [this](const QKeySequence& keys, auto slot) {
        auto* shortcut = new QShortcut(keys, this);
        shortcut->setContext(Qt::WidgetWithChildrenShortcut);
        connect(shortcut, &QShortcut::activated, this, slot);
    };
    bind(QKeySequence(Qt::Key_Space), &ReplayPage::togglePlay);
    bind(QKeySequence(Qt::Key_Right), &ReplayPage::stepForward);
    bind(QKeySequence(Qt::Key_Left), &ReplayPage::stepBackward);
    bind(QKeySequence(Qt::Key_PageUp), [this] { setTimeS(timeS_ + 1.0); });
    bind(QKeySequence(Qt::Key_PageDown), [this] { setTimeS(timeS_ - 1.0); });
    bind(QKeySequence(Qt::Key_Home), [this] {
        if (run_) setTimeS(run_->startS());
    });
    bind(QKeySequence(Qt::Key_End), [this] {
        if (run_) setTimeS(run_->endS());
    });
    bind(QKeySequence(Qt::Key_1), [this] { setSpeed(1.0); });
    bind(QKeySequence(Qt::Key_0), [this] { setSpeed(10.0); });
    bind(QKeySequence::Open, &ReplayPage::chooseRun);
}

void ReplayPage::chooseRun() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open a run record"),
        run_ ? QString::fromStdString(run_->path().parent_path().string()) : QString(),
        tr("Run records (run.sqlite *.sqlite);;All files (*)"));
    if (!path.isEmpty()) openRun(path);
}

bool ReplayPage::openRun(const QString& path) {
    std::unique_ptr<ReplayRun> opened;
    try {
        opened = std::make_unique<ReplayRun>(path.toStdString());
    } catch (const std::exception& e) {
        // ReplayRun's reasons are English; the page's frame around them is translated.
        lastError_ = tr("Not opened: %1").arg(QString::fromStdString(e.what()));
        status_->setText(lastError_);
        status_->setStyleSheet(QStringLiteral("color: #bf616a;"));
        emit runRefused(path, lastError_);
        return false;
    }
    pause();
    run_ = std::move(opened);
    lastError_.clear();
    status_->setStyleSheet({});
    status_->setText(tr("Replaying %1").arg(QDir::toNativeSeparators(path)));
    showRunInfo();
    fillFigures();
    settingSlider_ = true;
    slider_->setRange(0, sliderValueFor(run_->endS()));
    slider_->setValue(0);
    settingSlider_ = false;
    slider_->setEnabled(true);
    play_->setEnabled(true);
    timeS_ = std::nan("");  // so that the first setTimeS draws
    setTimeS(run_->startS());
    emit runOpened(path);
    emit seriesLoaded(run_->series(), run_->startS(), run_->endS());
    return true;
}

ReplaySeries ReplayPage::seriesIn(double fromS, double toS) const {
    return run_ ? run_->seriesIn(fromS, toS) : ReplaySeries{};
}

void ReplayPage::showRunInfo() {
    const records::RunInfo& info = run_->info();
    runName_->setText(QString::fromStdString(info.name));
    runConfig_->setText(QString::fromStdString(info.configName));
    runStart_->setText(QString::fromStdString(info.startUtc));
    runDuration_->setText(tr("%1 s recorded (controller time %2 s to %3 s)")
                              .arg(run_->durationS(), 0, 'f', 2)
                              .arg(run_->startS(), 0, 'f', 2)
                              .arg(run_->endS(), 0, 'f', 2));
    QStringList notes;
    if (!info.closed) notes << tr("not closed (the run was killed): read as far as committed");
    if (run_->decimated())
        notes << tr("rows left out or dropped: the figures are estimates from the rows kept");
    if (!info.notes.empty()) notes << QString::fromStdString(info.notes);
    notes << tr(
        "cable lengths and tensions are not recorded: the cables are drawn from the "
        "statics at the recorded cabin pose");
    runNotes_->setText(notes.join(QStringLiteral("; ")));
}

void ReplayPage::fillFigures() {
    const std::vector<ReplayFigure>& figures = run_->figures();
    figures_->clearContents();
    figures_->setRowCount(static_cast<int>(figures.size()));
    for (int row = 0; row < static_cast<int>(figures.size()); ++row) {
        const ReplayFigure& f = figures[static_cast<std::size_t>(row)];
        auto* name = new QTableWidgetItem(figureLabel(f));
        name->setData(Qt::UserRole, QString::fromStdString(f.key));
        name->setToolTip(tr("summary.json: %1").arg(QString::fromStdString(f.key)));
        auto* value = new QTableWidgetItem(figureValueText(f));
        value->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        if (f.value) {
            value->setData(Qt::UserRole, *f.value);
            value->setToolTip(QString::number(*f.value, 'g', 17));
        } else {
            value->setToolTip(
                tr("Not in the record: %1").arg(QString::fromStdString(f.unavailableReason)));
        }
        figures_->setItem(row, kFigureName, name);
        figures_->setItem(row, kFigureValue, value);
        figures_->setItem(row, kFigureUnit, new QTableWidgetItem(unitText(f.unit)));
        auto* window = new QTableWidgetItem(figureWindowText(f));
        window->setToolTip(window->text());
        figures_->setItem(row, kFigureWindow, window);
    }
}

int ReplayPage::sliderValueFor(double timeS) const {
    if (!run_) return 0;
    return static_cast<int>(std::lround((timeS - run_->startS()) * kMsPerS));
}

void ReplayPage::onSliderMoved(int valueMs) {
    if (settingSlider_ || !run_) return;
    setTimeS(run_->startS() + static_cast<double>(valueMs) / kMsPerS);
}

void ReplayPage::setTimeS(double timeS) {
    if (!run_) return;
    const double clamped = std::clamp(timeS, run_->startS(), run_->endS());
    if (clamped == timeS_) return;
    timeS_ = clamped;
    frame_ = std::make_unique<ReplayFrame>(run_->frameAt(timeS_));
    view_->show(frame_->scene);
    settingSlider_ = true;
    slider_->setValue(sliderValueFor(timeS_));
    settingSlider_ = false;
    QString readout = tr("t = %1 s of %2 s · %3")
                          .arg(timeS_ - run_->startS(), 0, 'f', 2)
                          .arg(run_->durationS(), 0, 'f', 2)
                          .arg(QString::fromStdString(frame_->phaseName));
    if (frame_->feedErrorMm) {
        const auto& e = *frame_->feedErrorMm;
        readout += tr(" · feed error %1, %2, %3 mm")
                       .arg(e[0], 0, 'f', 2)
                       .arg(e[1], 0, 'f', 2)
                       .arg(e[2], 0, 'f', 2);
    }
    timeReadout_->setText(readout);
    cursorLabel_->setText(tr("Cursor: controller time %1 s").arg(timeS_, 0, 'f', 3));
    emit timeChanged(timeS_);
}

void ReplayPage::play() {
    if (!run_ || playing_) return;
    if (timeS_ >= run_->endS()) setTimeS(run_->startS());  // from the start again
    playing_ = true;
    play_->setText(tr("Pause"));
    playClock_->start();
    playTimer_->start();
    emit playingChanged(true);
}

void ReplayPage::pause() {
    if (!playing_) return;
    playing_ = false;
    playTimer_->stop();
    play_->setText(tr("Play"));
    emit playingChanged(false);
}

void ReplayPage::togglePlay() {
    playing_ ? pause() : play();
}

void ReplayPage::stepForward() {
    pause();
    setTimeS(timeS_ + kStepS);
}

void ReplayPage::stepBackward() {
    pause();
    setTimeS(timeS_ - kStepS);
}

void ReplayPage::setSpeed(double speed) {
    const int index = speedBox_->findData(speed);
    if (index < 0) return;
    speed_ = speed;
    if (speedBox_->currentIndex() != index) speedBox_->setCurrentIndex(index);
}

void ReplayPage::advancePlayback() {
    // Advance by the wall time since the last tick, so that a slow frame does not slow the run.
    const double wallS = static_cast<double>(playClock_->restart()) / kMsPerS;
    setTimeS(timeS_ + speed_ * wallS);
    if (run_ && timeS_ >= run_->endS()) pause();
}

}  // namespace m3::ui
