#pragma once
// The console's replay page: a recorded run (run.sqlite) opened and scrubbed through. Its
// figures, recomputed from the record (ReplayRun), in a table; a time slider with play/pause
// and speed; the 3D view (ui/scene) showing the machine at the scrubbed instant; and an area
// for the run's plots, which the integrator fills (plotArea(), seriesLoaded, timeChanged).
//
// Keyboard (the page or any of its children focused): Space play/pause, Left/Right one step
// (0.1 s), Page Up/Down 1 s, Home/End the run's ends, 1 and 0 speed 1× and 10×, Ctrl+O open.
#include <QString>
#include <QWidget>
#include <memory>

#include "ui/replay/ReplayRun.hpp"
#include "ui/scene/SceneView.hpp"

class QComboBox;
class QElapsedTimer;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class QTimer;

namespace m3::ui {

class ReplayPage : public QWidget {
    Q_OBJECT

  public:
    /// Step of Left/Right and of the slider's arrows.
    static constexpr double kStepS = 0.1;

    /// `view`: the 3D view to show the frames in; null: createSceneView (Qt3D, or its
    /// fallback without OpenGL). The page takes it and puts its widget in its layout.
    explicit ReplayPage(QWidget* parent = nullptr, std::unique_ptr<SceneView> view = nullptr);
    ~ReplayPage() override;

    /// Opens the record at `path`. False when it is refused: the reason (naming the file) is
    /// shown in the page and kept in lastError(); a run already open stays open.
    bool openRun(const QString& path);
    QString lastError() const { return lastError_; }

    /// The open run (null before one is opened).
    const ReplayRun* run() const { return run_.get(); }
    /// The open run's recorded series, whole (null before a run): what the plots draw.
    const ReplaySeries* series() const { return run_ ? &run_->series() : nullptr; }
    /// The series of a time window only (empty before a run).
    ReplaySeries seriesIn(double fromS, double toS) const;

    /// The scrubbed instant, controller time (s), as in the record's t_s columns.
    double timeS() const { return timeS_; }
    /// The frame shown in the 3D view (null before a run).
    const ReplayFrame* frame() const { return frame_.get(); }
    bool isPlaying() const { return playing_; }
    double speed() const { return speed_; }

    /// Where the run's plots go: an empty area with a vertical layout and the cursor-time
    /// label at its foot; the integrator adds the plot widget to its layout.
    QWidget* plotArea() const { return plotArea_; }

    // The page's parts, for tests and accessibility checks.
    QTableWidget* figuresTable() const { return figures_; }
    QSlider* timeSlider() const { return slider_; }
    QLabel* timeReadout() const { return timeReadout_; }
    QLabel* cursorLabel() const { return cursorLabel_; }
    QLabel* statusLabel() const { return status_; }
    QPushButton* playButton() const { return play_; }
    QComboBox* speedBox() const { return speedBox_; }
    SceneView* sceneView() const { return view_.get(); }

  public slots:
    /// The file dialog, then openRun.
    void chooseRun();
    void setTimeS(double timeS);
    void play();
    void pause();
    void togglePlay();
    void stepForward();
    void stepBackward();
    /// 1 or 10 (the speeds offered); others are refused.
    void setSpeed(double speed);

  signals:
    void runOpened(const QString& path);
    void runRefused(const QString& path, const QString& reason);
    /// A run was opened: its whole recorded series and the span the slider covers (controller
    /// time, s). The reference is valid until the next runOpened (the page keeps the run).
    void seriesLoaded(const m3::ui::ReplaySeries& series, double startS, double endS);
    /// The scrubbed instant changed (controller time, s): the plots' cursor.
    void timeChanged(double timeS);
    void playingChanged(bool playing);

  private:
    void buildLayout(std::unique_ptr<SceneView> view);
    void addShortcuts();
    void showRunInfo();
    void fillFigures();
    void advancePlayback();
    void onSliderMoved(int valueMs);
    int sliderValueFor(double timeS) const;

    std::unique_ptr<ReplayRun> run_;
    std::unique_ptr<ReplayFrame> frame_;
    std::unique_ptr<SceneView> view_;
    QString lastError_;
    double timeS_ = 0.0;
    double speed_ = 1.0;
    bool playing_ = false;
    bool settingSlider_ = false;

    QPushButton* open_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* runName_ = nullptr;
    QLabel* runConfig_ = nullptr;
    QLabel* runStart_ = nullptr;
    QLabel* runDuration_ = nullptr;
    QLabel* runNotes_ = nullptr;
    QTableWidget* figures_ = nullptr;
    QPushButton* play_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QSlider* slider_ = nullptr;
    QLabel* timeReadout_ = nullptr;
    QWidget* plotArea_ = nullptr;
    QLabel* cursorLabel_ = nullptr;
    QTimer* playTimer_ = nullptr;
    std::unique_ptr<QElapsedTimer> playClock_;
};

}  // namespace m3::ui
