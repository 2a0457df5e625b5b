#include "ui/console/Theme.hpp"

#include <QApplication>
#include <QPalette>
#include <QStyle>
#include <QStyleFactory>

namespace m3::ui {

Theme parseTheme(const QString& name) {
    return name.compare(QLatin1String("light"), Qt::CaseInsensitive) == 0 ? Theme::Light
                                                                          : Theme::Dark;
}

QString themeName(Theme theme) {
    return theme == Theme::Light ? QStringLiteral("light") : QStringLiteral("dark");
}

void applyTheme(QApplication& app, Theme theme) {
    app.setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    QPalette p;
    if (theme == Theme::Dark) {
        const QColor window(0x1e, 0x21, 0x26), base(0x16, 0x18, 0x1c), text(0xd0, 0xd4, 0xda);
        p.setColor(QPalette::Window, window);
        p.setColor(QPalette::WindowText, text);
        p.setColor(QPalette::Base, base);
        p.setColor(QPalette::AlternateBase, window.lighter(115));
        p.setColor(QPalette::Text, text);
        p.setColor(QPalette::Button, QColor(0x2b, 0x2f, 0x36));
        p.setColor(QPalette::ButtonText, text);
        p.setColor(QPalette::Highlight, QColor(0x2f, 0x6f, 0xb5));
        p.setColor(QPalette::HighlightedText, QColor(0xf0, 0xf0, 0xf0));
        p.setColor(QPalette::ToolTipBase, base);
        p.setColor(QPalette::ToolTipText, text);
        p.setColor(QPalette::PlaceholderText, text.darker(160));
        p.setColor(QPalette::Disabled, QPalette::ButtonText, text.darker(200));
        p.setColor(QPalette::Disabled, QPalette::WindowText, text.darker(200));
        p.setColor(QPalette::Disabled, QPalette::Text, text.darker(200));
    } else {
        p = app.style()->standardPalette();
    }
    app.setPalette(p);
    app.setProperty("m3Theme", themeName(theme));
    // The machine's chain styles its own stages (StateStrip), under either theme.
    app.setStyleSheet(QStringLiteral("QLabel#stateReason { color:#e0a000; }"));
}

}  // namespace m3::ui
