#include "ui/console/MainWindow.hpp"

#include <QApplication>
#include <QCloseEvent>
#include <QHBoxLayout>
#include <QPainter>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

#include "core/sky/UtcTime.hpp"
#include "ui/console/MachineClient.hpp"
#include "ui/console/OperatePage.hpp"
#include "ui/console/SimulationBanner.hpp"
#include "ui/console/SkyClock.hpp"
#include "ui/console/StateStrip.hpp"
#include "ui/console/StopButton.hpp"

namespace m3::ui {

MainWindow::MainWindow(MachineClient& client, QWidget* parent)
    : QMainWindow(parent), client_(client) {
    setObjectName(QStringLiteral("mainWindow"));
    setWindowTitle(tr("M3 feed support — %1").arg(QString::fromStdString(client.config().name)));
    auto* central = new QWidget(this);
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(6, 6, 6, 2);
    auto* top = new QHBoxLayout;
    top->addWidget(new StopButton(client_, central));
    strip_ = new StateStrip(client_, central);
    top->addWidget(strip_, 1);
    clock_ = new SkyClock(central);
    top->addWidget(clock_);
    layout->addLayout(top);
    banner_ = new SimulationBanner(central);
    layout->addWidget(banner_);
    pages_ = new QTabWidget(central);
    pages_->setObjectName(QStringLiteral("pages"));
    pages_->setAccessibleName(tr("Console pages"));
    layout->addWidget(pages_, 1);
    setCentralWidget(central);
    replyLine_ = new QLabel(this);
    replyLine_->setObjectName(QStringLiteral("replyLine"));
    replyLine_->setAccessibleName(tr("Last command reply"));
    statusBar()->addWidget(replyLine_, 1);

    operate_ = new OperatePage(client_, pages_);
    addPage(QStringLiteral("operate"), operate_, tr("Operate"));

    connect(&client_, &MachineClient::snapshotUpdated, this, &MainWindow::onSnapshot);
    connect(&client_, &MachineClient::replied, this,
            [this](quint64, const QString& what, const service::CommandReply& reply) {
                onReply(what, reply);
            });
    banner_->setSimulated(client_.link().simulated(), tr("simulated devices"));
    // F1 e-stops whatever has focus, dialogs included: the filter sits on the application.
    QApplication::instance()->installEventFilter(new EStopKey(client_, this));
    restoreLayout();
}

MainWindow::~MainWindow() = default;

void MainWindow::addPage(const QString& key, QWidget* page, const QString& title) {
    // Pages other than Operate scroll: a page's own minimum size never pushes the window past
    // a 1280x800 screen (the Operate page's 3D view and plots shrink instead).
    QWidget* tab = page;
    if (key != QLatin1String("operate")) {
        auto* scroll = new QScrollArea(pages_);
        scroll->setWidgetResizable(true);
        scroll->setFrameShape(QFrame::NoFrame);
        scroll->setWidget(page);
        scroll->setObjectName(QStringLiteral("scroll_") + key);
        tab = scroll;
    }
    page->setObjectName(QStringLiteral("page_") + key);
    const int index = pages_->addTab(tab, title);
    pages_->setTabToolTip(index, tr("%1 (Alt+%2)").arg(title).arg(index + 1));
    if (index < 9) {
        auto* action = new QAction(this);
        action->setShortcut(QKeySequence(Qt::ALT | static_cast<Qt::Key>(Qt::Key_1 + index)));
        connect(action, &QAction::triggered, this,
                [this, index] { pages_->setCurrentIndex(index); });
        addAction(action);
    }
}

QWidget* MainWindow::pageAt(int index) const {
    QWidget* w = pages_->widget(index);
    if (auto* scroll = qobject_cast<QScrollArea*>(w)) return scroll->widget();
    return w;
}

bool MainWindow::showPage(const QString& key) {
    for (int i = 0; i < pages_->count(); ++i)
        if (pageAt(i)->objectName() == QStringLiteral("page_") + key) {
            pages_->setCurrentIndex(i);
            return true;
        }
    return false;
}

QStringList MainWindow::pageKeys() const {
    QStringList keys;
    for (int i = 0; i < pages_->count(); ++i) keys << pageAt(i)->objectName().mid(5);
    return keys;
}

void MainWindow::onSnapshot(const service::ServiceSnapshot& s) {
    clock_->showTime(s);
    if (client_.link().simulated())
        banner_->setSimulated(true,
                              tr("all devices simulated; simulated UTC %1")
                                  .arg(QString::fromStdString(sky::formatIso8601(s.utcUnixS))));
}

void MainWindow::onReply(const QString& what, const service::CommandReply& reply) {
    const QString when = QString::fromStdString(sky::formatIso8601(reply.utcUnixS));
    replyLine_->setText(
        reply.accepted
            ? tr("%1 %2: accepted").arg(when, what)
            : tr("%1 %2: refused — %3").arg(when, what, QString::fromUtf8(reply.reason.c_str())));
}

void MainWindow::restoreLayout() {
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1280, 800);
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/page"),
                      pages_->currentIndex() >= 0
                          ? pageAt(pages_->currentIndex())->objectName().mid(5)
                          : QString());
    QMainWindow::closeEvent(event);
}

void MainWindow::grabWindow(std::function<void(const QImage&)> done) {
    QWidget* scene = operate_->sceneWidget();
    const bool sceneShown = scene->isVisible() && operate_->sceneView().rendersScene();
    if (!sceneShown) {
        done(grab().toImage());
        return;
    }
    operate_->sceneView().grabFrame([this, scene, done](const QImage& frame) {
        QImage image = grab().toImage();
        if (!frame.isNull()) {
            QPainter painter(&image);
            const QPoint at = scene->mapTo(this, QPoint(0, 0));
            painter.drawImage(QRect(at, scene->size()), frame);
        }
        done(image);
    });
}

}  // namespace m3::ui
