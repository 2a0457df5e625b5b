#include "ui/console/SettingsPage.hpp"

#include <QApplication>
#include <QFormLayout>
#include <QSettings>

#include "ui/console/Theme.hpp"

namespace m3::ui {

SettingsPage::SettingsPage(const QString& about, QWidget* parent) : QWidget(parent) {
    auto* form = new QFormLayout(this);
    QSettings settings;
    theme_ = new QComboBox(this);
    theme_->setObjectName(QStringLiteral("themeChoice"));
    theme_->addItem(tr("Dark (control room at night)"), QStringLiteral("dark"));
    theme_->addItem(tr("Light"), QStringLiteral("light"));
    theme_->setCurrentIndex(
        parseTheme(settings.value(QStringLiteral("theme")).toString()) == Theme::Light ? 1 : 0);
    theme_->setAccessibleName(tr("Theme"));
    theme_->setToolTip(tr("The console's colours; applied at once"));
    form->addRow(tr("Theme"), theme_);
    connect(theme_, &QComboBox::currentIndexChanged, this, [this] {
        const QString name = theme_->currentData().toString();
        QSettings().setValue(QStringLiteral("theme"), name);
        if (auto* app = qobject_cast<QApplication*>(QApplication::instance()))
            applyTheme(*app, parseTheme(name));
    });

    language_ = new QComboBox(this);
    language_->setObjectName(QStringLiteral("languageChoice"));
    language_->addItem(tr("Follow the system (%1)").arg(QLocale::system().name()),
                       QStringLiteral("system"));
    language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
    language_->addItem(QStringLiteral("简体中文"), QStringLiteral("zh_CN"));
    const int at = language_->findData(
        settings.value(QStringLiteral("language"), QStringLiteral("system")).toString());
    language_->setCurrentIndex(at < 0 ? 0 : at);
    language_->setAccessibleName(tr("Language"));
    language_->setToolTip(tr("The console's language; applied at the next start"));
    form->addRow(tr("Language"), language_);
    note_ = new QLabel(this);
    note_->setObjectName(QStringLiteral("languageNote"));
    form->addRow(QString(), note_);
    connect(language_, &QComboBox::currentIndexChanged, this, [this] {
        QSettings().setValue(QStringLiteral("language"), language_->currentData().toString());
        note_->setText(tr("The language changes at the next start of the console."));
    });

    auto* info = new QLabel(about, this);
    info->setObjectName(QStringLiteral("aboutText"));
    info->setWordWrap(true);
    info->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("Machine"), info);
}

}  // namespace m3::ui
