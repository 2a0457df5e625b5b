#include "ui/console/HoldToConfirmButton.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

namespace m3::ui {

HoldToConfirmButton::HoldToConfirmButton(const QString& text, QWidget* parent)
    : QPushButton(text, parent) {
    ticker_.setInterval(30);
    connect(&ticker_, &QTimer::timeout, this, &HoldToConfirmButton::tick);
}

double HoldToConfirmButton::progress() const {
    if (!holding_) return 0.0;
    return std::clamp(static_cast<double>(held_.elapsed()) / holdMs_, 0.0, 1.0);
}

void HoldToConfirmButton::begin() {
    if (!isEnabled() || holding_) return;
    holding_ = true;
    held_.start();
    ticker_.start();
    setDown(true);
    update();
}

void HoldToConfirmButton::cancel() {
    holding_ = false;
    ticker_.stop();
    setDown(false);
    update();
}

void HoldToConfirmButton::tick() {
    if (!holding_) return;
    if (!isEnabled()) {
        cancel();
        return;
    }
    if (held_.elapsed() >= holdMs_) {
        cancel();
        emit confirmed();
        return;
    }
    update();
}

void HoldToConfirmButton::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) begin();
    event->accept();
}

void HoldToConfirmButton::mouseReleaseEvent(QMouseEvent* event) {
    // The release before the time is up cancels; a held press has already confirmed by now.
    if (event->button() == Qt::LeftButton) {
        tick();
        cancel();
    }
    event->accept();
}

void HoldToConfirmButton::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space) {
        if (!event->isAutoRepeat()) begin();
        event->accept();
        return;
    }
    QPushButton::keyPressEvent(event);
}

void HoldToConfirmButton::keyReleaseEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space) {
        if (!event->isAutoRepeat()) {
            tick();
            cancel();
        }
        event->accept();
        return;
    }
    QPushButton::keyReleaseEvent(event);
}

void HoldToConfirmButton::focusOutEvent(QFocusEvent* event) {
    cancel();
    QPushButton::focusOutEvent(event);
}

void HoldToConfirmButton::paintEvent(QPaintEvent* event) {
    QPushButton::paintEvent(event);
    const double p = progress();
    if (p <= 0.0) return;
    QPainter painter(this);
    QColor fill = palette().highlight().color();
    fill.setAlpha(110);
    painter.fillRect(QRectF(0, 0, width() * p, height()), fill);
}

}  // namespace m3::ui
