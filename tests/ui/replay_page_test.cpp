// The replay page offscreen (QT_QPA_PLATFORM=offscreen: the 3D view is its fallback there) on
// a real run's record: its figures table shows the numbers of the run's summary.json, the
// slider moves the time readout and the frame shown, the keys play and step, a file that is
// not a run record is refused in the page with a reason naming it.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractSlider>
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTest>
#include <fstream>
#include <functional>
#include <memory>

#include "ReplayTestSupport.hpp"
#include "ui/replay/ReplayFigureText.hpp"
#include "ui/replay/ReplayPage.hpp"
#include "ui/scene/SceneView.hpp"

namespace m3::ui {
namespace {

namespace fs = std::filesystem;

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new m3::test::ScratchFiles("replay-page"));

/// A 3D view that keeps what it was given to show.
class RecordingSceneView : public SceneView {
  public:
    void show(const SceneState& state) override {
        ++shown;
        last = state;
    }
    void setCameraPreset(CameraPreset) override {}
    QWidget* widget() override { return &widget_; }
    bool rendersScene() const override { return false; }
    QString unavailableReason() const override { return QStringLiteral("test view"); }
    void grabFrame(std::function<void(const QImage&)> done) override { done(QImage()); }

    int shown = 0;
    SceneState last;

  private:
    QLabel widget_{QStringLiteral("test view")};
};

class ReplayPageTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { runDir() = test::simulateShortRun("run"); }
    static fs::path& runDir() {
        static fs::path dir;
        return dir;
    }
    static QString recordPath() {
        return QString::fromStdString((runDir() / "run.sqlite").string());
    }
};

TEST_F(ReplayPageTest, TheFiguresTableShowsTheSummarysNumbers) {
    ReplayPage page;
    QSignalSpy loaded(&page, &ReplayPage::seriesLoaded);
    ASSERT_TRUE(page.openRun(recordPath())) << page.lastError().toStdString();
    EXPECT_EQ(loaded.count(), 1);
    const nlohmann::json summary = test::readSummary(runDir());
    const QTableWidget* table = page.figuresTable();
    ASSERT_GT(table->rowCount(), 20);
    int compared = 0;
    for (int row = 0; row < table->rowCount(); ++row) {
        const std::string key = table->item(row, 0)->data(Qt::UserRole).toString().toStdString();
        const QString shown = table->item(row, 1)->text();
        const ReplayFigure* figure = page.run()->figure(key);
        ASSERT_NE(figure, nullptr) << key;
        const std::optional<double> expected = test::summaryValue(summary, key);
        ASSERT_TRUE(test::summaryHas(summary, key)) << key;
        if (!figure->value) {
            // The record lacks it, or its window had no cycle (the summary's null).
            EXPECT_EQ(shown, figure->unavailableReason.empty() ? QStringLiteral("none (no cycle)")
                                                               : QStringLiteral("unavailable"))
                << key;
            if (figure->unavailableReason.empty()) {
                EXPECT_FALSE(expected.has_value()) << key;
            }
            continue;
        }
        ASSERT_TRUE(expected.has_value()) << key;
        // The summary's number rounded as the table rounds; the full value behind the cell.
        EXPECT_EQ(shown.toStdString(), figureNumberText(*figure, *expected).toStdString()) << key;
        EXPECT_NEAR(table->item(row, 1)->data(Qt::UserRole).toDouble(), *expected,
                    1e-9 * std::max(1.0, std::abs(*expected)))
            << key;
        EXPECT_FALSE(table->item(row, 2)->text().isEmpty() && !figure->isCount) << key;
        EXPECT_FALSE(table->item(row, 3)->text().isEmpty()) << key;
        ++compared;
    }
    EXPECT_GE(compared, 71);  // every figure the record holds (71 today)
    // For people: the page as it shows the record (build/test-artefacts/replay_page.png).
    page.resize(1280, 900);
    page.grab().save(QStringLiteral(M3_ARTEFACT_DIR "/replay_page.png"));
    // One figure by hand, independent of the page's formatting helpers.
    for (int row = 0; row < table->rowCount(); ++row)
        if (table->item(row, 0)->data(Qt::UserRole).toString() == "cabin_error_mm.y.rms") {
            const double rms = summary["cabin_error_mm"]["y"]["rms"].get<double>();
            EXPECT_EQ(table->item(row, 1)->text(), QString::number(rms, 'f', 4));
            EXPECT_EQ(table->item(row, 2)->text(), QStringLiteral("mm"));
            EXPECT_TRUE(table->item(row, 3)->text().startsWith(QStringLiteral("tracking")));
        }
}

TEST_F(ReplayPageTest, MovingTheSliderMovesTheReadoutAndTheFrame) {
    ReplayPage page;
    ASSERT_TRUE(page.openRun(recordPath()));
    QSignalSpy times(&page, &ReplayPage::timeChanged);
    const QString readoutBefore = page.timeReadout()->text();
    const ReplayFrame before = *page.frame();
    EXPECT_EQ(before.measurementIndex, 0u);

    QSlider* slider = page.timeSlider();
    slider->setValue(slider->maximum() / 2);
    const double expectedS = page.run()->startS() + (slider->maximum() / 2) / 1000.0;
    EXPECT_NEAR(page.timeS(), expectedS, 1e-9);
    ASSERT_EQ(times.count(), 1);
    EXPECT_NEAR(times.front().front().toDouble(), expectedS, 1e-9);
    EXPECT_NE(page.timeReadout()->text(), readoutBefore);
    EXPECT_TRUE(page.timeReadout()->text().contains(QStringLiteral("tracking")));
    EXPECT_TRUE(page.cursorLabel()->text().contains(QString::number(expectedS, 'f', 3)));

    const ReplayFrame& after = *page.frame();
    EXPECT_GT(after.measurementIndex, before.measurementIndex);
    EXPECT_LE(after.recordedTimeS, expectedS);
    EXPECT_GT(after.recordedTimeS, expectedS - 0.01);
    EXPECT_NE(after.scene.cabin.translation(), before.scene.cabin.translation());
    // The frame shown is the record's at that instant.
    const ReplayFrame direct = page.run()->frameAt(expectedS);
    EXPECT_EQ(after.cabinPose, direct.cabinPose);
    EXPECT_EQ(after.legLengthsM, direct.legLengthsM);
    // And the view got it (offscreen: the fallback, which prints the cabin's position).
    auto* fallback = dynamic_cast<FallbackSceneView*>(page.sceneView());
    ASSERT_NE(fallback, nullptr);
    const Vec3 cabin = after.scene.cabin.translation();
    EXPECT_TRUE(fallback->text().contains(QString::number(cabin.z(), 'f', 3)));
    EXPECT_TRUE(fallback->text().contains(QString::number(cabin.x(), 'f', 3)));
}

TEST_F(ReplayPageTest, TheViewShowsTheFrameAtTheSlidersTime) {
    auto recording = std::make_unique<RecordingSceneView>();
    RecordingSceneView* view = recording.get();
    ReplayPage page(nullptr, std::move(recording));
    ASSERT_TRUE(page.openRun(recordPath()));
    ASSERT_EQ(view->shown, 1);
    EXPECT_EQ(view->last.cabinPose, page.run()->frameAt(page.run()->startS()).cabinPose);
    QSlider* slider = page.timeSlider();
    for (int value : {slider->maximum() / 4, slider->maximum() / 2, slider->maximum()}) {
        slider->setValue(value);
        const ReplayFrame expected = page.run()->frameAt(page.run()->startS() + value / 1000.0);
        EXPECT_EQ(view->last.cabinPose, expected.cabinPose) << value;
        EXPECT_EQ(view->last.stewart.legLengthsM, expected.scene.stewart.legLengthsM) << value;
        EXPECT_EQ(view->last.feedPositionM, expected.scene.feedPositionM) << value;
    }
    EXPECT_EQ(view->shown, 4);
}

TEST_F(ReplayPageTest, KeysStepAndPlay) {
    ReplayPage page;
    ASSERT_TRUE(page.openRun(recordPath()));
    page.resize(1000, 700);
    page.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&page));
    page.activateWindow();
    page.timeSlider()->setFocus();
    const double start = page.timeS();
    QTest::keyClick(page.timeSlider(), Qt::Key_Right);
    EXPECT_NEAR(page.timeS(), start + ReplayPage::kStepS, 1e-9);
    QTest::keyClick(page.timeSlider(), Qt::Key_Left);
    EXPECT_NEAR(page.timeS(), start, 1e-9);

    QTest::keyClick(page.timeSlider(), Qt::Key_0);
    EXPECT_EQ(page.speed(), 10.0);
    EXPECT_EQ(page.speedBox()->currentData().toDouble(), 10.0);
    QTest::keyClick(page.timeSlider(), Qt::Key_Space);
    EXPECT_TRUE(page.isPlaying());
    QTest::qWait(400);
    QTest::keyClick(page.timeSlider(), Qt::Key_Space);
    EXPECT_FALSE(page.isPlaying());
    // At 10× about 4 s of run time went by in 0.4 s (a loaded machine draws fewer frames).
    EXPECT_GT(page.timeS() - start, 1.0);
    EXPECT_LT(page.timeS() - start, 6.0);
    QTest::keyClick(page.timeSlider(), Qt::Key_End);
    EXPECT_EQ(page.timeS(), page.run()->endS());
}

TEST_F(ReplayPageTest, AFileThatIsNotARunRecordIsRefusedInThePage) {
    ReplayPage page;
    const fs::path garbage = m3::test::ScratchFiles::freshDir("garbage") / "notes.sqlite";
    std::ofstream(garbage) << "not a database\n";
    const QString path = QString::fromStdString(garbage.string());
    QSignalSpy refused(&page, &ReplayPage::runRefused);
    EXPECT_FALSE(page.openRun(path));
    EXPECT_EQ(refused.count(), 1);
    EXPECT_TRUE(page.statusLabel()->text().contains(path))
        << page.statusLabel()->text().toStdString();
    EXPECT_TRUE(page.lastError().contains(QStringLiteral("not a run record")));
    EXPECT_EQ(page.run(), nullptr);
    EXPECT_FALSE(page.timeSlider()->isEnabled());

    // A run already open stays open when the next file is refused.
    ASSERT_TRUE(page.openRun(recordPath()));
    EXPECT_FALSE(page.openRun(path));
    ASSERT_NE(page.run(), nullptr);
    EXPECT_EQ(QString::fromStdString(page.run()->path().string()), recordPath());
}

TEST_F(ReplayPageTest, RunInfoAndAccessibleControls) {
    ReplayPage page;
    ASSERT_TRUE(page.openRun(recordPath()));
    EXPECT_EQ(page.series()->errorTimeS.size(), page.run()->series().errorTimeS.size());
    ASSERT_NE(page.plotArea(), nullptr);
    EXPECT_TRUE(page.plotArea()->isAncestorOf(page.cursorLabel()));
    const records::RunInfo& info = page.run()->info();
    bool sawName = false, sawStart = false;
    for (QLabel* label : page.findChildren<QLabel*>()) {
        sawName = sawName || label->text() == QString::fromStdString(info.name);
        sawStart = sawStart || label->text() == QString::fromStdString(info.startUtc);
    }
    EXPECT_TRUE(sawName);
    EXPECT_TRUE(sawStart);
    // Every control has an accessible name and a tooltip.
    for (QWidget* w : page.findChildren<QWidget*>())
        if (qobject_cast<QAbstractButton*>(w) || qobject_cast<QAbstractSlider*>(w) ||
            qobject_cast<QComboBox*>(w) || qobject_cast<QTableWidget*>(w)) {
            if (page.figuresTable()->isAncestorOf(w)) continue;  // its scroll bars, corner
            EXPECT_FALSE(w->accessibleName().isEmpty()) << w->metaObject()->className();
            EXPECT_FALSE(w->toolTip().isEmpty()) << w->accessibleName().toStdString();
        }
}

}  // namespace
}  // namespace m3::ui
