#include "ui/console/StopButton.hpp"

#include <QApplication>
#include <QKeyEvent>

#include "ui/console/MachineClient.hpp"

namespace m3::ui {

StopButton::StopButton(MachineClient& client, QWidget* parent) : QPushButton(parent) {
    setText(tr("STOP"));
    setObjectName(QStringLiteral("stopButton"));
    setAccessibleName(tr("Emergency stop"));
    setToolTip(tr("Emergency stop: drives off, brakes on (F1, from anywhere)"));
    setMinimumSize(150, 64);
    setFocusPolicy(Qt::NoFocus);  // a click never moves focus away from a held jog key
    setStyleSheet(QStringLiteral(
        "QPushButton#stopButton { background: #c81414; color: white; font-size: 22pt;"
        " font-weight: bold; border: 3px solid #ffd200; border-radius: 8px; padding: 4px 18px; }"
        "QPushButton#stopButton:pressed { background: #8c0000; }"));
    connect(this, &QPushButton::pressed, this, [&client] { client.eStop(); });
}

EStopKey::EStopKey(MachineClient& client, QObject* parent) : QObject(parent), client_(client) {}

bool EStopKey::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::KeyPress || event->type() == QEvent::ShortcutOverride) {
        auto* key = static_cast<QKeyEvent*>(event);
        if (key->key() == kKey) {
            if (event->type() == QEvent::KeyPress && !key->isAutoRepeat()) client_.eStop();
            event->accept();
            return event->type() == QEvent::KeyPress;
        }
    }
    return QObject::eventFilter(watched, event);
}

}  // namespace m3::ui
