#pragma once
// The large red STOP on every page (issue 10): one click e-stops the machine through the link's
// lock-free flag, whatever is pending. EStopKey makes a key do the same whatever has focus (a
// text field, a table, a dialog): an application-wide event filter sees the key before any
// widget does.
#include <QObject>
#include <QPushButton>

namespace m3::ui {

class MachineClient;

class StopButton : public QPushButton {
    Q_OBJECT
  public:
    StopButton(MachineClient& client, QWidget* parent = nullptr);
};

/// F1 (as LinuxCNC's consoles) e-stops from anywhere in the application.
class EStopKey : public QObject {
    Q_OBJECT
  public:
    static constexpr int kKey = Qt::Key_F1;
    explicit EStopKey(MachineClient& client, QObject* parent = nullptr);
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    MachineClient& client_;
};

}  // namespace m3::ui
