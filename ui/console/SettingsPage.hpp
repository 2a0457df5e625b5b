#pragma once
// The console's settings, kept between runs (QSettings): the theme (applied at once) and the
// language (follows the locale unless chosen; applied at the next start, when every text is
// built in it).
#include <QComboBox>
#include <QLabel>
#include <QWidget>

namespace m3::ui {

class SettingsPage : public QWidget {
    Q_OBJECT
  public:
    explicit SettingsPage(const QString& about, QWidget* parent = nullptr);

  private:
    QComboBox* theme_ = nullptr;
    QComboBox* language_ = nullptr;
    QLabel* note_ = nullptr;
};

}  // namespace m3::ui
