#pragma once
// The operator console's window (issue 10): STOP, the machine's chain and the clock always on
// top, the SIMULATION banner under them whenever a device is simulated, and the pages below.
// Layout, page and settings are kept between runs (QSettings).
#include <QLabel>
#include <QMainWindow>
#include <QTabWidget>

#include "core/service/MachineLink.hpp"

namespace m3::ui {

class MachineClient;
class StateStrip;
class SimulationBanner;
class SkyClock;
class OperatePage;
class SettingsPage;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(MachineClient& client, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Adds a page (its objectName is `page_<key>`: `--page KEY` selects it).
    void addPage(const QString& key, QWidget* page, const QString& title);
    /// Shows the page with this key; false when there is none.
    bool showPage(const QString& key);
    QStringList pageKeys() const;

    OperatePage& operatePage() { return *operate_; }
    StateStrip& stateStrip() { return *strip_; }
    QTabWidget& pages() { return *pages_; }
    /// The whole window as drawn, the 3D view's last frame composited in (a grab of a window
    /// holding a native OpenGL surface leaves it blank). Delivered on the GUI thread.
    void grabWindow(std::function<void(const QImage&)> done);

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    void onSnapshot(const service::ServiceSnapshot& snapshot);
    void onReply(const QString& what, const service::CommandReply& reply);
    void restoreLayout();
    /// The page in tab `index` (inside its scroll area).
    QWidget* pageAt(int index) const;

    MachineClient& client_;
    StateStrip* strip_ = nullptr;
    SimulationBanner* banner_ = nullptr;
    SkyClock* clock_ = nullptr;
    QTabWidget* pages_ = nullptr;
    OperatePage* operate_ = nullptr;
    QLabel* replyLine_ = nullptr;
};

}  // namespace m3::ui
