// The console in each of its languages (Qt Linguist translations built by the project and
// embedded under :/i18n): a page rendered in English and in Simplified Chinese, the texts
// translated, the glyphs present in the font that draws them (a missing CJK font draws empty
// boxes), a screenshot of each saved as a test artefact.
#include <gtest/gtest.h>

#include <QFontMetrics>
#include <QLabel>
#include <QTabWidget>
#include <QTranslator>

#include "tests/ui/ConsoleTestSupport.hpp"
#include "ui/console/StateStrip.hpp"

namespace m3::ui {
namespace {

struct Rendered {
    QString stop, stage, firstTab;
    bool glyphsPresent = true;
};

Rendered renderIn(const QString& language) {
    QTranslator translator;
    const bool loaded =
        language == QLatin1String("en") ||
        translator.load(QStringLiteral("m3_console_") + language, QStringLiteral(":/i18n"));
    EXPECT_TRUE(loaded) << "no embedded translation for " << language.toStdString();
    if (language != QLatin1String("en")) QApplication::installTranslator(&translator);
    Rendered r;
    {
        auto console = test::makeConsole(("lang-" + language).toStdString());
        MainWindow& w = console->window();
        EXPECT_TRUE(test::waitUntil([&] { return console->client().haveSnapshot(); }, 5.0));
        QTest::qWait(300);
        r.stop = test::find(w, "stopButton")->text();
        r.stage = w.stateStrip().currentStageText();
        r.firstTab = w.pages().tabText(0);
        for (const QString& text : {r.stop, r.stage, r.firstTab}) {
            const QFontMetrics metrics(test::find(w, "stopButton")->font());
            for (const QChar c : text)
                if (!c.isSpace() && !metrics.inFontUcs4(c.unicode())) r.glyphsPresent = false;
        }
        w.grab().save(QStringLiteral(M3_ARTEFACT_DIR "/console-") + language +
                      QStringLiteral(".png"));
    }
    QApplication::removeTranslator(&translator);
    return r;
}

TEST(ConsoleLanguage, EnglishAndSimplifiedChinese) {
    const Rendered en = renderIn(QStringLiteral("en"));
    EXPECT_EQ(en.stop, QStringLiteral("STOP"));
    EXPECT_EQ(en.stage, QStringLiteral("E-stop"));
    EXPECT_EQ(en.firstTab, QStringLiteral("Operate"));
    EXPECT_TRUE(en.glyphsPresent);

    const Rendered zh = renderIn(QStringLiteral("zh_CN"));
    EXPECT_EQ(zh.stop, QString::fromUtf8("停止"));
    EXPECT_EQ(zh.stage, QString::fromUtf8("急停"));
    EXPECT_EQ(zh.firstTab, QString::fromUtf8("运行"));
    EXPECT_TRUE(zh.glyphsPresent) << "no CJK font: Chinese would be drawn as empty boxes";
}

}  // namespace
}  // namespace m3::ui
