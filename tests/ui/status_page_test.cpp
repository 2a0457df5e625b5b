// The status page on a real machine service (simulated world, real time), offscreen: the page
// shows the controller's tensions and the loop's period, a fault injected from its form raises
// an alarm in its list, Acknowledge marks it (and the mark survives a new page), and the event
// log lists the commands and persists after reopening.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QApplication>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QTableWidget>
#include <chrono>
#include <fstream>
#include <memory>
#include <thread>

#include "app/service/MachineService.hpp"
#include "core/sky/UtcTime.hpp"
#include "tests/core/ObservationFixtures.hpp"
#include "tests/core/ScratchFiles.hpp"
#include "tests/integration/SessionFixture.hpp"
#include "ui/console/MachineClient.hpp"
#include "ui/status/StatusPage.hpp"

namespace m3::ui {
namespace {

const auto* const kScratch =
    ::testing::AddGlobalTestEnvironment(new test::ScratchFiles("m3-status-page"));

using Clock = std::chrono::steady_clock;

std::unique_ptr<app::MachineService> makeService(const std::string& name) {
    app::MachineServiceOptions options;
    options.session.seed = 7;
    double t = 0.0;
    std::string error;
    EXPECT_TRUE(sky::parseIso8601("2026-12-18T01:00:00Z", t, error)) << error;
    options.utcStartUnixS = t;
    options.queuePath = (test::ScratchFiles::freshDir(name) / "queue.sqlite").string();
    return std::make_unique<app::MachineService>(
        test::shippedFiftyMetreModel(), sim::loadSimSettings(test::defaultConfigPath()), options);
}

/// Runs the event loop until pred() or timeoutS of wall time.
template <typename Pred>
bool pumpUntil(double timeoutS, Pred pred) {
    const auto t0 = Clock::now();
    while (std::chrono::duration<double>(Clock::now() - t0).count() < timeoutS) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        if (pred()) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    QCoreApplication::processEvents();
    return pred();
}

template <typename T>
T* find(QWidget& page, const char* objectName) {
    T* w = page.findChild<T*>(QString::fromLatin1(objectName));
    EXPECT_NE(w, nullptr) << objectName;
    return w;
}

/// The row of `table` whose column `column` contains `text`, or -1.
int rowWith(QTableWidget* table, int column, const QString& text) {
    for (int r = 0; r < table->rowCount(); ++r)
        if (table->item(r, column) && table->item(r, column)->text().contains(text)) return r;
    return -1;
}

QString allEvents(QTableWidget* events) {
    QString out;
    for (int r = 0; r < events->rowCount(); ++r)
        out += events->item(r, 1)->text() + QStringLiteral(" | ") + events->item(r, 2)->text() +
               QStringLiteral("\n");
    return out;
}

TEST(StatusPage, ShowsTheFiguresInjectsAFaultAcknowledgesItsAlarmAndKeepsTheLog) {
    auto service = makeService("page");
    service->start();
    MachineClient client(*service);
    const QString logPath = QString::fromStdString(
        (test::ScratchFiles::freshDir("page-log") / "events.sqlite").string());
    auto recorder = std::make_unique<EventRecorder>(client, logPath);
    EXPECT_TRUE(recorder->persistent()) << recorder->error().toStdString();
    auto page = std::make_unique<StatusPage>(client, *recorder);
    page->resize(1400, 1000);
    page->show();

    // The figures: the controller's tensions, the loop's period.
    auto* cables = find<QTableWidget>(*page, "statusCables");
    auto* period = find<QLabel>(*page, "loopPeriod");
    ASSERT_TRUE(cables && period);
    ASSERT_TRUE(pumpUntil(5.0, [&] {
        return client.haveSnapshot() && cables->item(0, 0) != nullptr &&
               client.snapshot().timing.cycles > 100;
    }));
    const service::ServiceSnapshot& s = client.snapshot();
    // No path loaded: the controller has no tension of its own (the supervisor checks the
    // window's middle), and the page says so rather than show that number.
    ASSERT_FALSE(s.tensionFromPlan);
    for (int i = 0; i < kCableCount; ++i)
        EXPECT_EQ(cables->item(i, 0)->text(), QStringLiteral("— (no plan)"));
    const QString periodText = period->text();
    std::printf("  loop period: %s; cable 1: %s N\n", qPrintable(periodText),
                qPrintable(cables->item(0, 0)->text()));
    EXPECT_TRUE(periodText.contains(QString::number(s.timing.periodMsMean, 'f', 3)) ||
                pumpUntil(1.0, [&] {
                    return period->text().contains(
                        QString::number(client.snapshot().timing.periodMsMean, 'f', 3));
                }));
    EXPECT_TRUE(periodText.contains(QString::number(1e3 * s.controlPeriodS, 'f', 3)));
    EXPECT_GT(s.timing.periodMsMean, 0.0);
    // Every control has its accessible name and tooltip.
    for (QWidget* w : page->findChildren<QWidget*>()) {
        if (qobject_cast<QAbstractButton*>(w) || qobject_cast<QComboBox*>(w) ||
            qobject_cast<QTableWidget*>(w)) {
            EXPECT_FALSE(w->accessibleName().isEmpty()) << qPrintable(w->objectName());
            EXPECT_FALSE(w->toolTip().isEmpty()) << qPrintable(w->objectName());
        }
    }

    // The simulation panel: shown (the link is simulated). A winch drive fault on winch 3.
    auto* panel = find<QGroupBox>(*page, "simulationPanel");
    ASSERT_NE(panel, nullptr);
    EXPECT_TRUE(panel->isVisible());
    auto* device = find<QComboBox>(*page, "faultDevice");
    auto* mode = find<QComboBox>(*page, "faultMode");
    auto* channel = find<QComboBox>(*page, "faultChannel");
    ASSERT_TRUE(device && mode && channel);
    device->setCurrentIndex(
        device->findData(static_cast<int>(service::SimFaultDevice::CableDrives)));
    mode->setCurrentIndex(mode->findData(static_cast<int>(service::SimFaultMode::WinchFault)));
    ASSERT_TRUE(channel->isEnabled());
    channel->setCurrentIndex(channel->findData(2));
    find<QAbstractButton>(*page, "injectFaultButton")->click();

    auto* alarms = find<QTableWidget>(*page, "alarmList");
    auto* faults = find<QTableWidget>(*page, "activeFaults");
    ASSERT_TRUE(alarms && faults);
    constexpr int kAckColumn = 5, kTextColumn = 6;
    ASSERT_TRUE(pumpUntil(5.0, [&] {
        return rowWith(alarms, kTextColumn, QStringLiteral("winch 3 drive fault")) >= 0;
    })) << allEvents(find<QTableWidget>(*page, "eventLog")).toStdString();
    int row = rowWith(alarms, kTextColumn, QStringLiteral("winch 3 drive fault"));
    EXPECT_EQ(alarms->item(row, kAckColumn)->text(), StatusPage::tr("no"));
    EXPECT_TRUE(alarms->item(row, kTextColumn)->font().bold());  // stands out
    const QString sequence = alarms->item(row, 0)->text();
    std::printf("  alarm %s: %s\n", qPrintable(sequence),
                qPrintable(alarms->item(row, kTextColumn)->text()));
    EXPECT_EQ(faults->rowCount(), 1);
    EXPECT_GE(client.snapshot().unacknowledgedAlarms, 1);
    EXPECT_EQ(find<QLabel>(*page, "unacknowledgedAlarms")->text(),
              StatusPage::tr("%n unacknowledged", nullptr, client.snapshot().unacknowledgedAlarms));

    page->grab().save(QStringLiteral(M3_ARTEFACT_DIR "/status-page.png"));

    // Acknowledge the selected alarm.
    alarms->selectRow(row);
    find<QAbstractButton>(*page, "acknowledgeButton")->click();
    ASSERT_TRUE(pumpUntil(3.0, [&] {
        const int r = rowWith(alarms, 0, sequence);
        return r >= 0 && alarms->item(r, kAckColumn)->text() == StatusPage::tr("yes");
    }));
    row = rowWith(alarms, 0, sequence);
    EXPECT_FALSE(alarms->item(row, kTextColumn)->font().bold());

    // Clear the fault from the list.
    faults->selectRow(0);
    find<QAbstractButton>(*page, "clearFaultButton")->click();
    ASSERT_TRUE(pumpUntil(3.0, [&] { return faults->rowCount() == 0; }));

    // The event log lists the commands with their replies, the alarm and the state.
    auto* events = find<QTableWidget>(*page, "eventLog");
    ASSERT_TRUE(pumpUntil(2.0, [&] {
        return allEvents(events).contains(QStringLiteral("clear simulator fault"));
    })) << allEvents(events).toStdString();
    const QString logged = allEvents(events);
    std::printf("%s", qPrintable(logged));
    EXPECT_TRUE(
        logged.contains(QStringLiteral("inject fault: cable drives, winch drive fault, "
                                       "channel 3: accepted")));
    EXPECT_TRUE(logged.contains(QStringLiteral("acknowledge alarm %1: accepted").arg(sequence)));
    EXPECT_TRUE(logged.contains(QStringLiteral("alarm | alarm %1").arg(sequence)));
    EXPECT_TRUE(logged.contains(QStringLiteral("state | state estop")));

    // A page change: the new page shows the same events (recorded once, not again), and the
    // acknowledgement kept by the service.
    QCoreApplication::processEvents();
    const int before = static_cast<int>(recorder->recent().size());
    page.reset();
    page = std::make_unique<StatusPage>(client, *recorder);
    page->show();
    events = find<QTableWidget>(*page, "eventLog");
    alarms = find<QTableWidget>(*page, "alarmList");
    ASSERT_TRUE(pumpUntil(2.0, [&] { return rowWith(alarms, 0, sequence) >= 0; }));
    EXPECT_EQ(alarms->item(rowWith(alarms, 0, sequence), kAckColumn)->text(),
              StatusPage::tr("yes"));
    EXPECT_TRUE(allEvents(events).startsWith(logged)) << allEvents(events).toStdString();
    const int shown = events->rowCount();
    EXPECT_EQ(shown, static_cast<int>(recorder->recent().size()));
    EXPECT_EQ(shown, before);

    // The console restarted: a new recorder reads the file; the commands are there.
    page.reset();
    recorder.reset();
    {
        EventLog file(logPath.toStdString());
        EXPECT_EQ(file.size(), shown);  // each event once, whatever the pages
    }
    recorder = std::make_unique<EventRecorder>(client, logPath);
    page = std::make_unique<StatusPage>(client, *recorder);
    events = find<QTableWidget>(*page, "eventLog");
    const QString reloaded = allEvents(events);
    EXPECT_TRUE(reloaded.startsWith(logged)) << reloaded.toStdString();
    EXPECT_TRUE(reloaded.contains(
        QStringLiteral("inject fault: cable drives, winch drive fault, channel 3: accepted")));

    // A log file that is not one: the page says so and goes on without it.
    const std::string bad = (test::ScratchFiles::freshDir("bad-log") / "events.sqlite").string();
    {
        std::ofstream out(bad);
        out << "this is not a database, it is a text file that happens to be here\n";
    }
    EventRecorder badRecorder(client, QString::fromStdString(bad));
    EXPECT_FALSE(badRecorder.persistent());
    EXPECT_FALSE(badRecorder.error().isEmpty());
    StatusPage noLog(client, badRecorder);
    EXPECT_TRUE(find<QLabel>(noLog, "eventLogStatus")
                    ->text()
                    .contains(QStringLiteral("not an SQLite database")));
    std::printf("  %s\n", qPrintable(find<QLabel>(noLog, "eventLogStatus")->text()));
    page.reset();
    recorder.reset();
    service->stop();
}

}  // namespace
}  // namespace m3::ui
