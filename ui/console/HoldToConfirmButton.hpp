#pragma once
// A button for hazardous actions (home, abort, e-stop reset): it acts only when held down for
// its confirmation time, with the progress drawn across it, never on a plain click. Releasing
// early, or losing focus, cancels. Keyboard: holding Space does the same (auto-repeat ignored).
#include <QElapsedTimer>
#include <QPushButton>
#include <QTimer>

namespace m3::ui {

class HoldToConfirmButton : public QPushButton {
    Q_OBJECT
  public:
    explicit HoldToConfirmButton(const QString& text, QWidget* parent = nullptr);
    void setHoldTimeMs(int ms) { holdMs_ = ms; }
    int holdTimeMs() const { return holdMs_; }
    /// 0..1 while held.
    double progress() const;

  signals:
    /// Held for the whole confirmation time.
    void confirmed();

  protected:
    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void focusOutEvent(QFocusEvent* event) override;
    void paintEvent(QPaintEvent* event) override;

  private:
    void begin();
    void cancel();
    void tick();

    int holdMs_ = 800;
    bool holding_ = false;
    QElapsedTimer held_;
    QTimer ticker_;
};

}  // namespace m3::ui
