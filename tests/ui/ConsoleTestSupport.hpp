#pragma once
// Shared by the console's tests: the console on the simulated machine in a scratch folder (its
// own settings, queue and event log), waits that keep the event loop running, and clicks.
#include <unistd.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QPushButton>
#include <QStandardPaths>
#include <QTest>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/console/Console.hpp"
#include "core/sky/UtcTime.hpp"
#include "ui/console/HoldToConfirmButton.hpp"

namespace m3::ui::test {

/// A fresh folder under the system's temporary folder.
inline std::string scratchDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("m3-console-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

inline double utcOf(const char* iso) {
    double t = 0.0;
    std::string error;
    if (!sky::parseIso8601(iso, t, error)) throw std::runtime_error(error);
    return t;
}

/// Runs the event loop until pred holds (true) or timeoutS pass (false).
inline bool waitUntil(const std::function<bool()>& pred, double timeoutS) {
    QElapsedTimer t;
    t.start();
    while (!pred()) {
        if (static_cast<double>(t.elapsed()) > timeoutS * 1000.0) return false;
        QTest::qWait(20);
    }
    return true;
}

inline std::unique_ptr<app::Console> makeConsole(const std::string& name,
                                                 const char* utc = "2026-12-18T01:00:00Z") {
    QStandardPaths::setTestModeEnabled(true);
    app::ConsoleOptions options;
    options.configPath = std::string(M3_SOURCE_DIR) + "/resources/config/fast50m.yaml";
    options.utcUnixS = utcOf(utc);
    options.dataDir = scratchDir(name);
    options.seed = 3;
    auto console = std::make_unique<app::Console>(options);
    console->window().resize(1280, 800);
    console->window().show();
    return console;
}

template <typename W = QPushButton>
W* find(QWidget& root, const char* objectName) {
    return root.findChild<W*>(QLatin1String(objectName));
}

/// A press held for the button's confirmation time and a little more, as an operator does.
inline void pressAndHold(HoldToConfirmButton& button) {
    QTest::mousePress(&button, Qt::LeftButton);
    QTest::qWait(button.holdTimeMs() + 200);
    QTest::mouseRelease(&button, Qt::LeftButton);
}

}  // namespace m3::ui::test
