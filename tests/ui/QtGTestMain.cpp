// The main of the console's Qt tests: a QApplication for the widgets, then GoogleTest. Offscreen
// unless the run chose a platform (ctest's environment: offscreen for the widget tests, xcb
// under Xvfb for the 3D ones; test discovery runs without that environment).
#include <gtest/gtest.h>

#include <QApplication>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
