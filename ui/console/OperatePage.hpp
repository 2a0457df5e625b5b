#pragma once
// The operator's main page: the machine in 3D (the controller's belief, and the plant's truth
// apart in simulation), the feed's errors now, and the live plots beside it.
#include <QLabel>
#include <QWidget>
#include <memory>

#include "core/service/MachineLink.hpp"
#include "ui/scene/SceneState.hpp"
#include "ui/scene/SceneView.hpp"

class QVBoxLayout;

namespace m3::ui {

class MachineClient;
class SceneFeeder;

class OperatePage : public QWidget {
    Q_OBJECT
  public:
    explicit OperatePage(MachineClient& client, QWidget* parent = nullptr);
    ~OperatePage() override;
    SceneView& sceneView() { return *view_; }
    /// Where the live plots go (the integrator's PlotsPage).
    QVBoxLayout* plotArea() { return plotArea_; }
    /// Draws this path ahead of the feed (an observation's preview).
    void setPathAhead(const Polyline& pointsM);
    /// Whole-window screenshots: the 3D view's widget and its last frame.
    QWidget* sceneWidget() { return view_->widget(); }

  private:
    void onSnapshot(const service::ServiceSnapshot& snapshot);

    MachineClient& client_;
    std::unique_ptr<SceneView> view_;
    SceneFeeder* feeder_ = nullptr;
    QLabel* readout_ = nullptr;
    QVBoxLayout* plotArea_ = nullptr;
    std::uint64_t pathVersion_ = 0;
};

}  // namespace m3::ui
