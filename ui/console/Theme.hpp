#pragma once
// The console's two themes: dark for a control room at night (low luminance, no pure white;
// red kept for the e-stop and alarms only) and light for daytime commissioning.
#include <QString>

class QApplication;

namespace m3::ui {

enum class Theme { Dark, Light };
/// "dark" / "light"; anything else reads as dark.
Theme parseTheme(const QString& name);
QString themeName(Theme theme);
void applyTheme(QApplication& app, Theme theme);

}  // namespace m3::ui
